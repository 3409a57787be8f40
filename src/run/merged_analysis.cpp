// The analysis of a merged run directory, recomputed from its saved configurations.
#include "arches/merged_analysis.h"

#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "arches/analysis_files.h"
#include "arches/run_directory_analysis.h"

namespace arches {

void write_merged_analysis(const std::string& run_dir, const PointAnalysisDef& def, const std::string& program) {
    std::ifstream in(run_dir + "/scenario.resolved.json");
    const nlohmann::json sc = nlohmann::json::parse(in, nullptr, false);
    const nlohmann::json::json_pointer key("/output/configurations");
    if (sc.is_object() && sc.contains(key) && sc[key] == false) {
        std::fprintf(stderr, "%s: warning: output.configurations is false, so the analysis cannot be recomputed; no "
                             "analysis.json written\n", program.c_str());
        return;
    }
    write_analysis(run_dir, analyze_run_directory(run_dir, def));
}

}  // namespace arches
