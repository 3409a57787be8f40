// arches_viewer: a live pile inside a b2World (the embedding API), drawn with
// Dear ImGui on GLFW + OpenGL 2. Tap with a chosen Gamma, colour by Tr sigma or
// arch membership, arches as segments, forces as line widths, pause / step /
// speed, load a run's saved configuration, drop rigid boxes into the pile.
// Headless use (the ctest under xvfb-run): --frames N --screenshot out.png.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl2.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "arches/arch_finder.h"
#include "arches/supports.h"
#include "demo_scene.h"
#include "pile_view.h"
#include "screenshot.h"

namespace {

struct Options {
    int grains = 200;
    double box_width = 12.39;     // L of a fresh pile [d]
    double presettle = 20.0;      // settling of a fresh pile in the double engine [sqrt(d/g)]
    uint64_t seed = 1;
    std::string load;             // LAMMPS-style dump of a run (last frame)
    int frames = 0;               // 0: run until the window is closed
    std::string screenshot;       // written after the last frame
    int steps_per_frame = 200;    // speed [time steps per frame]
    int drop_box_at = -1;         // frame at which a box is dropped (headless scripts)
    int tap_at = -1;              // frame at which a tap starts
    double gamma = 4.0;           // tap intensity
    std::string colour = "stress";
    int width = 1200, height = 800;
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
    double ms_per_step = 0.0;     // wall time of the last frame's steps (and snapshot) per step [ms]
    double ms_per_frame = 0.0;    // the same for the whole frame's simulation [ms]
};

void panel(Ui& ui, std::unique_ptr<arches::viewer::DemoScene>& scene) {
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(300, 0), ImGuiCond_FirstUseEver);
    ImGui::Begin("arches");
    const arches::Configuration& c = scene->configuration();
    const arches::Supports s = arches::find_supports(c);
    const arches::ArchStructure a = arches::find_arches(c, s);
    ImGui::Text("t = %.2f   N = %zu   contacts %zu", scene->time(), c.grains.size(), c.contacts.size());
    ImGui::Text("arches %zu (%d grains), births %lld", a.arches.size(), a.grains_in_arches,
                static_cast<long long>(scene->contact_births()));
    ImGui::Text("%.1f fps  sim %.1f ms/frame  %.3f ms/step", ImGui::GetIO().Framerate, ui.ms_per_frame,
                ui.ms_per_step);
    ImGui::Separator();
    ImGui::Checkbox("pause", &ui.paused);
    ImGui::SameLine();
    if (ImGui::Button("step")) scene->step(1);
    ImGui::SameLine();
    if (ImGui::Button("step frame")) scene->step(ui.steps_per_frame);
    ImGui::SliderInt("steps/frame", &ui.steps_per_frame, 1, 2000);
    ImGui::Separator();
    ImGui::SliderFloat("Gamma", &ui.gamma, 0.5f, 10.0f, "%.2f");
    if (ImGui::Button(scene->tapping() ? "tapping..." : "tap")) scene->tap(ui.gamma);
    ImGui::SliderFloat("box x", &ui.box_x, 1.0f, static_cast<float>(c.box_width - 1.0));
    if (ImGui::Button("drop box")) scene->drop_box(ui.box_x);
    ImGui::Separator();
    int colour = ui.view.colour == arches::viewer::ColourBy::StressTrace ? 0 : 1;
    ImGui::RadioButton("colour: Tr sigma", &colour, 0);
    ImGui::SameLine();
    ImGui::RadioButton("arches", &colour, 1);
    ui.view.colour = colour == 0 ? arches::viewer::ColourBy::StressTrace : arches::viewer::ColourBy::ArchMembership;
    ImGui::Checkbox("arch segments", &ui.view.show_arches);
    ImGui::SameLine();
    ImGui::Checkbox("forces", &ui.view.show_forces);
    float fw = static_cast<float>(ui.view.force_width);
    ImGui::SliderFloat("force width [R]", &fw, 0.05f, 0.8f, "%.2f");
    ui.view.force_width = fw;
    ImGui::Checkbox("fixed colour scale", &ui.scale.fixed);
    ImGui::Separator();
    ImGui::InputText("file", ui.path, sizeof(ui.path));
    if (ImGui::Button("load")) {
        try {
            scene = std::make_unique<arches::viewer::DemoScene>(arches::viewer::read_saved_configuration(ui.path));
            ui.message = "loaded " + std::string(ui.path);
        } catch (const std::exception& e) {
            ui.message = e.what();
        }
    }
    if (!ui.message.empty()) ImGui::TextWrapped("%s", ui.message.c_str());
    ImGui::End();
}

}  // namespace

int main(int argc, char** argv) {
    Options opt;
    CLI::App app{"arches_viewer: a live granular pile in a b2World"};
    app.add_option("-n,--grains", opt.grains, "grains of a fresh pile")->capture_default_str();
    app.add_option("--box-width", opt.box_width, "box width L of a fresh pile [d]")->capture_default_str();
    app.add_option("--presettle", opt.presettle, "settling of a fresh pile in the double engine [sqrt(d/g)]")
        ->capture_default_str();
    app.add_option("--seed", opt.seed, "seed of the dilute start")->capture_default_str();
    app.add_option("--load", opt.load, "start from a run's configurations.bin (last frame, with contact histories) or LAMMPS-style dump");
    app.add_option("--frames", opt.frames, "stop after this many frames (0: until closed)")->capture_default_str();
    app.add_option("--screenshot", opt.screenshot, "write a PNG of the last frame");
    app.add_option("--steps-per-frame", opt.steps_per_frame, "time steps per frame")->capture_default_str();
    app.add_option("--drop-box-at", opt.drop_box_at, "frame at which a rigid box is dropped");
    app.add_option("--tap-at", opt.tap_at, "frame at which a tap starts");
    app.add_option("--gamma", opt.gamma, "tap intensity Gamma")->capture_default_str();
    app.add_option("--colour", opt.colour, "stress or arches")->check(CLI::IsMember({"stress", "arches"}));
    app.add_option("--size", opt.width, "window width [px]")->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    opt.height = opt.width * 2 / 3;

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

    std::unique_ptr<arches::viewer::DemoScene> scene;
    try {
        if (!opt.load.empty())
            scene = std::make_unique<arches::viewer::DemoScene>(arches::viewer::read_saved_configuration(opt.load));
        else {
            arches::viewer::DemoDef def;
            def.grains = opt.grains;
            def.box_width = opt.box_width;
            def.presettle_time = opt.presettle;
            def.seed = opt.seed;
            scene = std::make_unique<arches::viewer::DemoScene>(def);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "arches_viewer: %s\n", e.what());
        return 1;
    }
    Ui ui;
    ui.steps_per_frame = opt.steps_per_frame;
    ui.gamma = static_cast<float>(opt.gamma);
    ui.box_x = static_cast<float>(0.5 * scene->configuration().box_width);
    ui.view.colour = opt.colour == "arches" ? arches::viewer::ColourBy::ArchMembership
                                            : arches::viewer::ColourBy::StressTrace;

    int exit_code = 0;
    arches::viewer::TriangleBatch batch;
    for (int frame = 0; !glfwWindowShouldClose(window); ++frame) {
        glfwPollEvents();
        if (frame == opt.drop_box_at) scene->drop_box(ui.box_x);
        if (frame == opt.tap_at) scene->tap(ui.gamma);
        try {
            if (!ui.paused) {
                const auto t0 = std::chrono::steady_clock::now();
                scene->step(ui.steps_per_frame);
                ui.ms_per_frame =
                    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
                ui.ms_per_step = ui.ms_per_frame / ui.steps_per_frame;
            }
        } catch (const std::exception& e) {
            std::fprintf(stderr, "arches_viewer: %s\n", e.what());
            ui.paused = true;
            ui.message = e.what();
        }
        ImGui_ImplOpenGL2_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        panel(ui, scene);
        int w = 0, h = 0;
        glfwGetFramebufferSize(window, &w, &h);
        batch.clear();
        arches::viewer::draw_pile(batch, ImVec2(320.0f, 10.0f),
                                  ImVec2(static_cast<float>(w) - 10.0f, static_cast<float>(h) - 10.0f),
                                  scene->configuration(), scene->boxes(), ui.view, ui.scale);
        arches::viewer::draw_legend(ui.view, ui.scale);
        ImGui::Render();
        glViewport(0, 0, w, h);
        glClearColor(0.12f, 0.13f, 0.16f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        batch.draw(w, h);  // the pile under the panels
        ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
        const bool last = opt.frames > 0 && frame + 1 >= opt.frames;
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
