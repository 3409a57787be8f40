// arches: tapped granular piles and the arches inside them.
#include <cstdio>
#include <exception>

#include "arches/errors.h"
#include "commands.h"

int main(int argc, char** argv) {
    CLI::App app{"arches: a 2D DEM of tapped granular piles that finds the arches inside them"};
    app.set_version_flag("--version", std::string("arches ") + ARCHES_VERSION);
    app.require_subcommand(1);
    arches::cli::add_model_command(app);
    arches::cli::add_deposit_command(app);
    arches::cli::add_run_command(app);
    arches::cli::add_validate_command(app);
    arches::cli::add_report_command(app);
    arches::cli::add_analyze_command(app);
    arches::cli::add_merge_command(app);
    arches::cli::add_export_command(app);
    arches::cli::add_status_command(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    } catch (const arches::cli::ExitWith& e) {
        std::fprintf(stderr, "%s\n", e.message.c_str());
        return e.code;
    } catch (const arches::InvalidParameter& e) {
        std::fprintf(stderr, "arches: error: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "arches: error: %s\n", e.what());
        return 1;
    }
    return 0;
}
