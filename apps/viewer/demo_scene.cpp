#include "demo_scene.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "arches/arch_finder.h"
#include "arches/box_motion.h"
#include "arches/errors.h"
#include "arches/pile.h"
#include "arches/scene.h"
#include "arches/supports.h"

namespace arches::viewer {

namespace {
Configuration presettled(const DemoDef& def) {
    PileDef pd;
    pd.box_width = def.box_width;
    Pile pile(pd);
    DepositionDef dep;
    dep.grain_count = def.grains;
    dep.seed = def.seed;
    deposit_dilute(pile, dep);
    pile.step(static_cast<int64_t>(def.presettle_time / pd.time_step));
    return pile.configuration();
}
}  // namespace

DemoScene::DemoScene(const DemoDef& def) { build(presettled(def), def.law); }
DemoScene::DemoScene(const Configuration& saved, const box2d::GranularDef& law) { build(saved, law); }

void DemoScene::build(const Configuration& start, const box2d::GranularDef& law) {
    pile_ = std::make_unique<box2d::GranularPile>(&world_, law);
    pile_->set_contact_observer(&chronology_);
    box2d::BoxDef box;
    box.width = start.box_width;
    pile_->add_box(box);
    pile_->add_configuration(start);
    snapshot_ = pile_->configuration();
}

void DemoScene::step(int64_t steps) {
    drag_.follow(static_cast<double>(steps) * pile_->def().time_step);  // the target moves with the frame's time
    pile_->step(steps);
    snapshot_ = pile_->configuration();
}

void DemoScene::tap(double gamma) {
    if (tapping()) return;
    const BoxPulse pulse = BoxPulse::tap(gamma, pile_->time());
    pile_->set_box_pulse(pulse);
    tap_end_ = pulse.end_time();
}
bool DemoScene::tapping() const { return pile_->time() < tap_end_; }

void DemoScene::drop_box(double x) {
    double top = 0.0;
    for (const GrainState& g : snapshot_.grains) top = std::max(top, g.z);
    boxes_.push_back(drop_demo_box(world_, x, top));
}

SceneCounts DemoScene::counts() const {
    SceneCounts n;
    n.time = time();
    n.grains = static_cast<int64_t>(snapshot_.grains.size());
    n.contacts = static_cast<int64_t>(snapshot_.contacts.size());
    n.births = chronology_.births();
    const ArchStructure a = find_arches(snapshot_, find_supports(snapshot_));
    n.arches = static_cast<int64_t>(a.arches.size());
    n.grains_in_arches = a.grains_in_arches;
    for (const GrainState& g : snapshot_.grains) {
        n.mean_z += g.z;
        n.top_z = std::max(n.top_z, g.z);
    }
    if (n.grains > 0) n.mean_z /= static_cast<double>(n.grains);
    return n;
}

Configuration read_dump_last_frame(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InvalidParameter("--load", path, "a readable LAMMPS-style dump file");
    Configuration c;
    bool have_frame = false;
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("ITEM: TIMESTEP", 0) == 0) {
            std::getline(in, line);
            c = Configuration{};
            c.step = std::stoll(line);
        } else if (line.rfind("ITEM: BOX BOUNDS", 0) == 0) {
            double lo = 0.0, hi = 0.0;
            in >> lo >> hi;
            c.box_width = hi - lo;
            std::getline(in, line);
        } else if (line.rfind("ITEM: ATOMS", 0) == 0) {
            std::istringstream head(line.substr(11));
            std::vector<std::string> cols;
            for (std::string w; head >> w;) cols.push_back(w);
            auto col = [&](const char* name) {
                for (size_t k = 0; k < cols.size(); ++k)
                    if (cols[k] == name) return static_cast<int>(k);
                return -1;
            };
            const int ix = col("x"), iz = col("y"), ivx = col("vx"), ivz = col("vy"), iw = col("omegaz"),
                      ith = col("theta");
            if (ix < 0 || iz < 0)
                throw InvalidParameter(path + ": ITEM: ATOMS", line, "columns x and y (our vertical z)");
            c.grains.clear();
            while (in.peek() != 'I' && std::getline(in, line)) {
                if (line.empty()) continue;
                std::istringstream row(line);
                std::vector<double> v;
                for (double d; row >> d;) v.push_back(d);
                auto get = [&](int k) { return k >= 0 && k < static_cast<int>(v.size()) ? v[k] : 0.0; };
                if (static_cast<int>(v.size()) <= std::max(ix, iz))
                    throw InvalidParameter(path + ": atom row", line, std::to_string(cols.size()) + " numbers");
                c.grains.push_back({get(ix), get(iz), get(ith), get(ivx), get(ivz), get(iw)});
            }
            have_frame = true;
        }
    }
    if (!have_frame || c.grains.empty()) throw InvalidParameter("--load", path, "a dump with at least one frame of atoms");
    if (!(c.box_width > 1.0)) throw InvalidParameter(path + ": BOX BOUNDS x", format_value(c.box_width), "a width > 1 d");
    return c;
}

}  // namespace arches::viewer
