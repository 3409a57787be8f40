// arches_viewer: a live pile inside a b2World (the embedding API), drawn with
// Dear ImGui on GLFW + OpenGL 2, on either path of the library: --path pile (the
// default: GranularPile, every grain a b2Body, demo_scene.h) or --path field
// (GrainField, the fast path: thousands to 20 000 grains, field_scene.h). Tap with a chosen Gamma, colour by Tr sigma or
// arch membership, arches as segments, forces as line widths, pause / step /
// sub-steps per frame, the contact law (paper, soft, or f and zeta), zoom and pan,
// drag grains and boxes with the mouse, drop rigid boxes, load and replay the
// recorded taps of a run's configurations.bin.
// Headless use (the ctests under xvfb-run): --frames N --screenshot out.png, with
// the view (--zoom, --center), the frame (--frame) and a drag (--drag-*) scripted.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl2.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>
#include <optional>
#include <string>

#include "arches/arch_finder.h"
#include "arches/errors.h"
#include "arches/supports.h"
#include "demo_scene.h"
#include "field_scene.h"
#include "law_controls.h"
#include "mouse_controls.h"
#include "pile_view.h"
#include "saved_frames.h"
#include "screenshot.h"
#include "view_transform.h"

namespace {

using arches::viewer::DemoScene;
using arches::viewer::FieldScene;
using arches::viewer::LiveScene;
using arches::viewer::WorldPoint;

// Defaults of --path field where the pile path's differ (taken when the option is not given).
constexpr int kFieldGrains = 5000;
constexpr double kFieldPresettle = 10.0;  // [sqrt(d/g)], in the field with the live law

struct Options {
    std::string path = "pile";    // pile: GranularPile (PreSolve); field: GrainField
    int grains = 200;
    double box_width = 12.39;     // L of a fresh pile [d]
    double presettle = 20.0;      // settling of a fresh pile in the double engine [sqrt(d/g)]
    uint64_t seed = 1;
    std::string load;             // a run's configurations.bin or a LAMMPS-style dump
    int64_t frame = -1;           // frame index of a configurations.bin; -1: the last
    std::string preset = "paper"; // contact law of the live pile (the field's default: game)
    bool sleep = false;           // --path field: sleeping grains (GrainFieldDef::sleep, its defaults)
    int frames = 0;               // 0: run until the window is closed
    std::string screenshot;       // written after the last frame
    int steps_per_frame = 200;    // sub-steps of dt per frame
    int drop_box_at = -1;         // frame at which a box is dropped (headless scripts)
    int tap_at = -1;              // frame at which a tap starts
    double gamma = 4.0;           // tap intensity
    std::string colour = "stress";
    double zoom = 1.0;            // of the fitted view [-]
    std::string centre;           // "x,z" [d] at the middle of the view
    int drag_at = -1;             // frame at which a scripted drag grabs drag_from
    std::string drag_from, drag_to;  // "x,z" [d]
    int width = 1200, height = 800;
    // Which options were given (the field path has its own defaults for the others).
    bool grains_given = false, box_width_given = false, presettle_given = false, preset_given = false,
         steps_given = false;
};

struct Ui {
    bool paused = false;
    int steps_per_frame = 200;
    float gamma = 4.0f;
    float box_x = 6.0f;
    char path[512] = {0};
    std::string message;
    arches::viewer::ViewOptions view;
    arches::viewer::ColourScale scale;
    arches::viewer::Camera camera;
    arches::viewer::LawChoice law;  // the controls' choice
    std::string law_in_use;         // the applied one's name, for the read-out
    std::optional<arches::viewer::SavedFrames> saved;  // the loaded file, for the frame slider
    int frame = 0;                // index into saved->frames
    bool field = false;           // --path field: loaded frames go into a FieldScene
    arches::box2d::GrainSleepDef sleep;  // --path field: its sleeping (--sleep)
    double ms_per_step = 0.0;     // wall time of the last frame's steps per step [ms]
    double ms_per_frame = 0.0;    // the same for the whole frame's simulation [ms]
    double cpu_ms_per_frame = 0.0;  // the main thread's CPU time of the frame's simulation [ms]
    double ms_total = 0.0;        // the simulation's wall time over all frames [ms]
    double cpu_ms_total = 0.0;    // its CPU time [ms]
    int64_t frames_simulated = 0;
};

// "x,z" to a point; throws InvalidParameter naming the option.
WorldPoint parse_point(const std::string& option, const std::string& text) {
    double x = 0.0, z = 0.0;
    char tail = 0;
    if (std::sscanf(text.c_str(), "%lf,%lf%c", &x, &z, &tail) != 2)
        throw arches::InvalidParameter(option, text, "x,z: two numbers separated by a comma [d]");
    return {x, z};
}

// The fast path's scene of the loaded frame ui.frame: its grains and contacts at
// rest with their springs (GrainField::add_configuration) in a container of its
// box's width, no presettling.
arches::viewer::FieldDef field_def_of_frame(const Ui& ui, const arches::box2d::GranularDef& law) {
    arches::viewer::FieldDef def;
    def.start = std::make_shared<const arches::Configuration>(ui.saved->frames.at(static_cast<size_t>(ui.frame)).config);
    def.presettle_time = 0.0;
    def.law = law;
    def.sleep = ui.sleep;
    return def;
}

std::unique_ptr<LiveScene> scene_of_frame(const Ui& ui, const arches::box2d::GranularDef& law) {
    if (!ui.field) return std::make_unique<DemoScene>(ui.saved->frames.at(static_cast<size_t>(ui.frame)).config, law);
    return std::make_unique<FieldScene>(field_def_of_frame(ui, law));
}

void readouts(const Ui& ui, const LiveScene& scene) {
    const arches::viewer::SceneCounts n = scene.counts();
    const bool field = std::string(scene.path()) == "field";
    ImGui::Text("path %s (%s), law %s", scene.path(), field ? "GrainField" : "GranularPile",
                ui.law_in_use.c_str());
    ImGui::Text("t = %.2f   N = %lld   contacts %lld", n.time, static_cast<long long>(n.grains),
                static_cast<long long>(n.contacts));
    if (n.arches >= 0)
        ImGui::Text("arches %lld (%lld grains), births %lld", static_cast<long long>(n.arches),
                    static_cast<long long>(n.grains_in_arches), static_cast<long long>(n.births));
    else
        ImGui::Text("births %lld", static_cast<long long>(n.births));
    const float fps = ImGui::GetIO().Framerate;
    ImGui::Text("%.1f fps  sim %.1f ms/frame (CPU %.1f)", fps, ui.ms_per_frame, ui.cpu_ms_per_frame);
    ImGui::Text("%.3f ms/step", ui.ms_per_step);
    // Real-time factor: simulated time per wall second at this frame rate [sqrt(d/g) / s].
    const double per_frame = ui.steps_per_frame * scene.law().time_step;
    const double tau_per_s = ui.paused ? 0.0 : per_frame * fps;
    ImGui::Text("%.3g tau/frame, %.3g tau/s%s", per_frame, tau_per_s, scene.dragging() ? ", dragging" : "");
    // The same for a game's world of 5 cm grains (a time unit of 0.0714 s).
    if (field) {
        ImGui::Text("%.2f x real time for 5 cm grains", tau_per_s * arches::box2d::WorldUnits{}.time());
        const auto& f = static_cast<const arches::viewer::FieldScene&>(scene).field();
        if (f.def().sleep.enabled) ImGui::Text("asleep %d of %d grains", f.asleep_count(), f.grain_count());
    }
}

void run_controls(Ui& ui, LiveScene& scene) {
    ImGui::Checkbox("pause", &ui.paused);
    ImGui::SameLine();
    if (ImGui::Button("step")) scene.step(1);
    ImGui::SameLine();
    if (ImGui::Button("step frame")) scene.step(ui.steps_per_frame);
    ImGui::SliderInt("sub-steps/frame", &ui.steps_per_frame, 1, 2000);
    if (arches::viewer::law_controls(ui.law, scene.law())) {
        try {
            scene.set_contact_law(arches::viewer::law_of(ui.law));
            ui.law_in_use = arches::viewer::law_name(ui.law);
            ui.message.clear();
        } catch (const std::exception& e) {
            ui.message = e.what();
        }
    }
}

void tap_controls(Ui& ui, LiveScene& scene) {
    ImGui::SliderFloat("Gamma", &ui.gamma, 0.5f, 10.0f, "%.2f");
    if (ImGui::Button(scene.tapping() ? "tapping..." : "tap")) scene.tap(ui.gamma);
    ImGui::SliderFloat("box x", &ui.box_x, 1.0f, static_cast<float>(scene.box_width() - 1.0));
    if (ImGui::Button("drop box")) scene.drop_box(ui.box_x);
}

void view_controls(Ui& ui, bool overlays_cheap) {
    int colour = static_cast<int>(ui.view.colour);
    ImGui::RadioButton("colour: Tr sigma", &colour, static_cast<int>(arches::viewer::ColourBy::StressTrace));
    ImGui::SameLine();
    ImGui::RadioButton("arches", &colour, static_cast<int>(arches::viewer::ColourBy::ArchMembership));
    ImGui::SameLine();
    ImGui::RadioButton("speed", &colour, static_cast<int>(arches::viewer::ColourBy::Speed));
    ui.view.colour = static_cast<arches::viewer::ColourBy>(colour);
    ImGui::Checkbox("arch segments", &ui.view.show_arches);
    ImGui::SameLine();
    ImGui::Checkbox("forces", &ui.view.show_forces);
    if (!overlays_cheap && (ui.view.show_arches || ui.view.show_forces)) {
        ImGui::SameLine();
        ImGui::TextDisabled("(the analysis of every frame)");
    }
    float fw = static_cast<float>(ui.view.force_width);
    ImGui::SliderFloat("force width [R]", &fw, 0.05f, 0.8f, "%.2f");
    ui.view.force_width = fw;
    ImGui::Checkbox("fixed colour scale", &ui.scale.fixed);
    if (ImGui::Button("reset view")) ui.camera.reset();
    ImGui::SameLine();
    ImGui::Text("zoom %.2f", ui.camera.zoom);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("wheel: zoom about the cursor; right or middle drag: pan");
}

void file_controls(Ui& ui, std::unique_ptr<LiveScene>& scene) {
    ImGui::InputText("file", ui.path, sizeof(ui.path));
    if (ImGui::Button("load")) {
        try {
            ui.saved = arches::viewer::read_saved_frames(ui.path);
            ui.frame = static_cast<int>(ui.saved->frames.size()) - 1;
            scene = scene_of_frame(ui, scene->law());
            ui.message = "loaded " + std::string(ui.path);
        } catch (const std::exception& e) {
            ui.message = e.what();
        }
    }
    if (!ui.saved || !ui.saved->has_taps) return;
    // Replay: a recorded tap, shown paused; un-pause to run the live pile from it.
    if (ImGui::SliderInt("frame", &ui.frame, 0, static_cast<int>(ui.saved->frames.size()) - 1)) {
        scene = scene_of_frame(ui, scene->law());
        ui.paused = true;
    }
    ImGui::Text("%s", arches::viewer::describe_frame(*ui.saved, static_cast<size_t>(ui.frame)).c_str());
}

void panel(Ui& ui, std::unique_ptr<LiveScene>& scene) {
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(300, 0), ImGuiCond_FirstUseEver);
    ImGui::Begin("arches");
    readouts(ui, *scene);
    ImGui::Separator();
    run_controls(ui, *scene);
    ImGui::Separator();
    tap_controls(ui, *scene);
    ImGui::Separator();
    view_controls(ui, std::string(scene->path()) == "pile");
    ImGui::Separator();
    file_controls(ui, scene);
    if (!ui.message.empty()) ImGui::TextWrapped("%s", ui.message.c_str());
    ImGui::End();
}

void add_options(CLI::App& app, Options& opt) {
    app.add_option("--path", opt.path,
                   "pile: GranularPile (every grain a b2Body, Box2D's contact pipeline); field: GrainField (the fast "
                   "path: grains stepped beside the b2World, the box a tapped kinematic body)")
        ->check(CLI::IsMember({"pile", "field"}))
        ->capture_default_str();
    app.add_option("-n,--grains", opt.grains, "grains of a fresh pile (--path field: 5000)")->capture_default_str();
    app.add_option("--box-width", opt.box_width, "box width L of a fresh pile [d] (--path field: 12.39 N/512)")
        ->capture_default_str();
    app.add_option("--presettle", opt.presettle,
                   "settling of a fresh pile in the double engine [sqrt(d/g)] (--path field: 10, in the field with the "
                   "live law)")
        ->capture_default_str();
    app.add_option("--seed", opt.seed, "seed of the dilute start")->capture_default_str();
    app.add_flag("--sleep", opt.sleep,
                 "--path field: grains at rest fall asleep and are not stepped until something touches them "
                 "(GrainFieldDef::sleep, docs/embedding.md \"Sleeping grains\")");
    app.add_option("--load", opt.load,
                   "start from a run's configurations.bin (a recorded tap, with contact histories) or a LAMMPS-style "
                   "dump (its last frame)");
    app.add_option("--frame", opt.frame, "frame index of the --load configurations.bin to start from (-1: the last)")
        ->capture_default_str();
    app.add_option("--preset", opt.preset, "contact law of the live pile: paper, soft or game (--path field: game)")
        ->capture_default_str();
    app.add_option("--frames", opt.frames, "stop after this many frames (0: until closed)")->capture_default_str();
    app.add_option("--screenshot", opt.screenshot, "write a PNG of the last frame");
    app.add_option("--steps-per-frame", opt.steps_per_frame,
                   "sub-steps of dt per frame (--path field: those of 1/60 s for 5 cm grains, 25 with the game preset)")
        ->capture_default_str();
    app.add_option("--drop-box-at", opt.drop_box_at, "frame at which a rigid box is dropped");
    app.add_option("--tap-at", opt.tap_at, "frame at which a tap starts");
    app.add_option("--gamma", opt.gamma, "tap intensity Gamma")->capture_default_str();
    app.add_option("--colour", opt.colour, "stress, arches or speed")
        ->check(CLI::IsMember({"stress", "arches", "speed"}));
    app.add_option("--zoom", opt.zoom, "zoom of the fitted view")->check(CLI::PositiveNumber)->capture_default_str();
    app.add_option("--center", opt.centre, "x,z [d] at the middle of the view (default: the fitted view's)");
    app.add_option("--drag-at", opt.drag_at, "frame at which a scripted drag grabs the body at --drag-from");
    app.add_option("--drag-from", opt.drag_from, "x,z [d] of the grain or box the scripted drag grabs");
    app.add_option("--drag-to", opt.drag_to, "x,z [d] the scripted drag pulls it to (held to the last frame)");
    app.add_option("--size", opt.width, "window width [px]")->capture_default_str();
}

// --load's file and --frame into the UI's saved frames, the frame described.
void load_frames(const Options& opt, Ui& ui) {
    ui.saved = arches::viewer::read_saved_frames(opt.load);
    ui.frame = static_cast<int>(arches::viewer::frame_index(*ui.saved, opt.frame));
    std::snprintf(ui.path, sizeof ui.path, "%s", opt.load.c_str());
    std::printf("arches_viewer: %s: %s\n", opt.load.c_str(),
                arches::viewer::describe_frame(*ui.saved, static_cast<size_t>(ui.frame)).c_str());
}

// The fast path's scene from the options: their field defaults where not given.
std::unique_ptr<LiveScene> start_field(const Options& opt, const arches::box2d::GranularDef& law, Ui& ui) {
    ui.field = true;
    ui.sleep.enabled = opt.sleep;
    arches::viewer::FieldDef def;
    if (!opt.load.empty()) {
        load_frames(opt, ui);
        def = field_def_of_frame(ui, law);  // no presettling unless asked
    }
    def.grains = opt.grains_given ? opt.grains : kFieldGrains;
    def.box_width = opt.box_width_given ? opt.box_width : 0.0;
    def.presettle_time = opt.presettle_given ? opt.presettle : def.start ? 0.0 : kFieldPresettle;
    def.seed = opt.seed;
    def.law = law;
    def.sleep = ui.sleep;
    // Off by default on this path: at 20 000 grains the analysis of a frame costs more than its steps.
    ui.view.show_arches = ui.view.show_forces = false;
    if (!opt.steps_given)
        ui.steps_per_frame = std::max(1, static_cast<int>(std::lround(arches::viewer::game_frame_time() / law.time_step)));
    return std::make_unique<FieldScene>(def);
}

// The scene and the state of the UI from the options; throws InvalidParameter.
std::unique_ptr<LiveScene> start(const Options& opt, Ui& ui) {
    const bool field = opt.path == "field";
    ui.law = arches::viewer::law_choice_named(field && !opt.preset_given ? "game" : opt.preset);
    ui.law_in_use = arches::viewer::law_name(ui.law);
    const arches::box2d::GranularDef law = arches::viewer::law_of(ui.law);
    if (opt.steps_per_frame < 1)
        throw arches::InvalidParameter("--steps-per-frame", std::to_string(opt.steps_per_frame), "a whole number >= 1");
    if (opt.frame != -1 && opt.load.empty())
        throw arches::InvalidParameter("--frame", std::to_string(opt.frame), "-1 without --load (a file to take it from)");
    ui.camera.zoom = opt.zoom;
    if (!opt.centre.empty()) {
        ui.camera.centre = parse_point("--center", opt.centre);
        ui.camera.centred = true;
    }
    if (opt.drag_at >= 0) {
        parse_point("--drag-from", opt.drag_from);
        parse_point("--drag-to", opt.drag_to);
    }
    ui.steps_per_frame = opt.steps_per_frame;
    ui.gamma = static_cast<float>(opt.gamma);
    ui.view.colour = opt.colour == "arches"  ? arches::viewer::ColourBy::ArchMembership
                     : opt.colour == "speed" ? arches::viewer::ColourBy::Speed
                                             : arches::viewer::ColourBy::StressTrace;
    if (field) return start_field(opt, law, ui);
    if (opt.sleep)
        throw arches::InvalidParameter("--sleep", "given with --path pile",
                                       "--path field (GranularPile's grains are b2Bodies that never sleep)");
    if (!opt.load.empty()) {
        load_frames(opt, ui);
        return scene_of_frame(ui, law);
    }
    arches::viewer::DemoDef def;
    def.grains = opt.grains;
    def.box_width = opt.box_width;
    def.presettle_time = opt.presettle;
    def.seed = opt.seed;
    def.law = law;
    return std::make_unique<DemoScene>(def);
}

// The frame's scripted events (headless tests); false if the scripted drag found nothing to grab.
bool scripted_events(const Options& opt, int frame, Ui& ui, LiveScene& scene) {
    if (frame == opt.drop_box_at) scene.drop_box(ui.box_x);
    if (frame == opt.tap_at) scene.tap(ui.gamma);
    if (opt.drag_at < 0 || frame < opt.drag_at) return true;
    const WorldPoint from = parse_point("--drag-from", opt.drag_from), to = parse_point("--drag-to", opt.drag_to);
    if (frame == opt.drag_at && !scene.grab(b2Vec2(static_cast<float>(from.x), static_cast<float>(from.z)))) {
        std::fprintf(stderr, "arches_viewer: invalid --drag-from = %s: expected a point inside a grain or box\n",
                     opt.drag_from.c_str());
        return false;
    }
    scene.drag_to(b2Vec2(static_cast<float>(to.x), static_cast<float>(to.z)));
    return true;
}

// This thread's CPU time [ms]: on a shared machine the wall time moves with the
// other jobs' load, the CPU time much less (Mesa's render threads are not counted).
double thread_cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

void simulate(Ui& ui, LiveScene& scene) {
    if (ui.paused) return;
    try {
        const auto t0 = std::chrono::steady_clock::now();
        const double cpu0 = thread_cpu_ms();
        scene.step(ui.steps_per_frame);
        ui.ms_per_frame = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        ui.cpu_ms_per_frame = thread_cpu_ms() - cpu0;
        ui.ms_per_step = ui.ms_per_frame / ui.steps_per_frame;
        ui.ms_total += ui.ms_per_frame;
        ui.cpu_ms_total += ui.cpu_ms_per_frame;
        ++ui.frames_simulated;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "arches_viewer: %s\n", e.what());
        ui.paused = true;
        ui.message = e.what();
    }
}

// The headless run's last read-out (the tests read mean z; docs/embedding.md quotes the times).
void print_summary(const Ui& ui, const LiveScene& scene, int frames, std::chrono::steady_clock::time_point start) {
    const arches::viewer::SceneCounts n = scene.counts();
    const double wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf("arches_viewer: path %s, N = %lld, law %s, %d steps/frame, t = %.4f, mean z = %.5f d, top z = %.4f d\n",
                scene.path(), static_cast<long long>(n.grains), ui.law_in_use.c_str(),
                ui.steps_per_frame, n.time, n.mean_z, n.top_z);
    const double simulated = std::max<double>(1.0, static_cast<double>(ui.frames_simulated));
    std::printf("arches_viewer: sim %.2f ms/frame wall, %.2f CPU (mean of %lld frames); whole frame %.2f ms wall "
                "(%.1f fps)\n",
                ui.ms_total / simulated, ui.cpu_ms_total / simulated, static_cast<long long>(ui.frames_simulated),
                wall / frames, 1000.0 * frames / wall);
}

}  // namespace

int main(int argc, char** argv) {
    Options opt;
    CLI::App app{"arches_viewer: a live granular pile in a b2World"};
    add_options(app, opt);
    CLI11_PARSE(app, argc, argv);
    opt.height = opt.width * 2 / 3;
    opt.grains_given = app.count("--grains") > 0;
    opt.box_width_given = app.count("--box-width") > 0;
    opt.presettle_given = app.count("--presettle") > 0;
    opt.preset_given = app.count("--preset") > 0;
    opt.steps_given = app.count("--steps-per-frame") > 0;

    // Files and options are checked before a window is opened: a bad --frame is one
    // line on stderr, with or without a display.
    Ui ui;
    std::unique_ptr<LiveScene> scene;
    try {
        const auto t0 = std::chrono::steady_clock::now();
        scene = start(opt, ui);
        // The start's cost (a fresh field pile settles first): bounded, and quoted in docs/embedding.md.
        std::printf("arches_viewer: path %s, %lld grains ready in %.2f s\n", scene->path(),
                    static_cast<long long>(scene->counts().grains),
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "arches_viewer: %s\n", e.what());
        return 1;
    }
    ui.box_x = static_cast<float>(0.5 * scene->box_width());

    if (!glfwInit()) {
        std::fprintf(stderr, "arches_viewer: glfwInit failed (no display? run under xvfb-run)\n");
        return 1;
    }
    glfwWindowHint(GLFW_VISIBLE, GLFW_TRUE);
    GLFWwindow* window = glfwCreateWindow(opt.width, opt.height, "arches viewer", nullptr, nullptr);
    if (!window) {
        std::fprintf(stderr, "arches_viewer: cannot create an OpenGL window\n");
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(opt.frames > 0 ? 0 : 1);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini next to the user's files
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL2_Init();

    int exit_code = 0;
    arches::viewer::TriangleBatch batch;
    const auto loop_start = std::chrono::steady_clock::now();
    for (int frame = 0; !glfwWindowShouldClose(window); ++frame) {
        glfwPollEvents();
        if (!scripted_events(opt, frame, ui, *scene)) {
            exit_code = 1;
            break;
        }
        simulate(ui, *scene);
        ImGui_ImplOpenGL2_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        panel(ui, scene);
        int w = 0, h = 0;
        glfwGetFramebufferSize(window, &w, &h);
        // The pile's screen rectangle: right of the panel.
        const ImVec2 lo(320.0f, 10.0f), hi(static_cast<float>(w) - 10.0f, static_cast<float>(h) - 10.0f);
        const arches::viewer::WorldRect fit = scene->extent();
        const arches::viewer::WorldToScreen view = arches::viewer::make_transform(lo, hi, fit, ui.camera);
        if (opt.drag_at < 0) arches::viewer::handle_mouse(ui.camera, *scene, view, lo, hi);  // a script holds its own drag
        batch.clear();
        scene->draw(batch, view, fit.z_max, ui.view, ui.scale);
        arches::viewer::draw_legend(ui.view, ui.scale);
        ImGui::Render();
        glViewport(0, 0, w, h);
        glClearColor(0.12f, 0.13f, 0.16f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        // The pile under the panels, clipped to its rectangle when zoomed or panned
        // (glScissor counts pixels from the bottom left).
        glEnable(GL_SCISSOR_TEST);
        glScissor(static_cast<GLint>(lo.x), static_cast<GLint>(h - hi.y), static_cast<GLsizei>(hi.x - lo.x),
                  static_cast<GLsizei>(hi.y - lo.y));
        batch.draw(w, h);
        glDisable(GL_SCISSOR_TEST);
        ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
        const bool last = opt.frames > 0 && frame + 1 >= opt.frames;
        if (last) print_summary(ui, *scene, frame + 1, loop_start);
        if (last && !opt.screenshot.empty()) {
            try {
                arches::viewer::save_screenshot(opt.screenshot, w, h);
                std::printf("arches_viewer: %d frames, t = %.3f, screenshot %s\n", frame + 1, scene->time(),
                            opt.screenshot.c_str());
            } catch (const std::exception& e) {
                std::fprintf(stderr, "arches_viewer: %s\n", e.what());
                exit_code = 1;
            }
        }
        glfwSwapBuffers(window);
        if (last) break;
    }
    ImGui_ImplOpenGL2_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window);
    glfwTerminate();
    return exit_code;
}
