// The engine's grain machinery for a host (arches/grain_kernel.h): the pile's
// grain store, integrator, broadphase, candidate list and force loop, wired as
// Pile::Impl wires them (pile_impl.h), without the box and its walls.
#include "arches/grain_kernel.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <type_traits>

#include "arches/errors.h"
#include "arches/pile.h"
#include "broadphase.h"
#include "candidate_list.h"
#include "force_loop.h"
#include "grain_store.h"
#include "integrator.h"

namespace arches {

namespace {
// force_loop.h's Events, forwarded to the host's KernelEvents (cold paths only).
struct Forward {
    KernelEvents& host;
    void begin_contact(int64_t& formed_step, uint64_t& formed_order, int32_t i, int32_t j) {
        host.begin_contact(formed_step, formed_order, i, j);
    }
    void end_contact(double& zeta, double& fn, double& ft, uint8_t& sliding, uint64_t order, int32_t i, int32_t j) {
        host.end_contact(zeta, fn, ft, sliding, order, i, j);
    }
    [[noreturn]] void overlap_fault(const char* kind, double overlap, int32_t i) {
        host.overlap_fault(kind, overlap, i);
        __builtin_unreachable();  // the host's must throw (KernelEvents)
    }
};
}  // namespace

// f(std::bool_constant<a>{}, ...) for run-time flags: the template pass compiled for
// each combination, chosen once per pass.
template <class F>
void with_flags(bool a, F&& f) {
    if (a)
        f(std::true_type{});
    else
        f(std::false_type{});
}
template <class F>
void with_flags(bool a, bool b, F&& f) {
    with_flags(a, [&](auto x) { with_flags(b, [&](auto y) { f(x, y); }); });
}
template <class F>
void with_flags(bool a, bool b, bool c, F&& f) {
    with_flags(a, [&](auto x) { with_flags(b, c, [&](auto y, auto z) { f(x, y, z); }); });
}

// Holes a candidate row keeps with motion-predictive fat boxes (set_motion_lead).
constexpr uint32_t kLeadSlack = 3;

struct GrainKernel::Impl {
    double scale;  // 1 / tree_unit [1/length]
    detail::GrainShape default_shape;
    bool poly = false;
    detail::GrainStore grains;
    detail::Broadphase broadphase;
    detail::CandidateList candidates;
    detail::ForceLoop force_loop;
    std::vector<detail::MovedGrain> moved;
    bool dirty = false;  // re-insertions or additions since the last candidate update
    uint64_t tree_version = 0;  // tree_version(): fat boxes or slots changed
    // After remove_swap: the broadphase's anchors in the new slot order, for the
    // rebuild at the next use (empty: no rebuild pending).
    std::vector<detail::FloatBox> pending_anchors;
    bool rebuild_pending = false;
    double lead_steps = 0.0;  // set_motion_lead: grain steps of motion ahead [-]
    double lead_cap = 0.0;    // ... at most this far [tree units]
    double drift_dt = 0.0;    // dt of the drift under way [time]
    struct Lead {
        float x, z;
    };
    std::vector<Lead> pending_leads;  // with pending_anchors
    std::vector<int32_t> near_wall;  // the drift's wall list: no walls here, never read
    std::vector<int32_t> hits;
    // Sleeping (enable_sleep), by slot: asleep[i] != 0, and how long grain i has been
    // slower than the sleep speed [time]. Empty while sleeping is off.
    bool sleep_on = false;
    double sleep_speed2 = 0.0, wake_speed2 = 0.0;  // squared [length^2/time^2]
    double sleep_time = 0.0;                       // [time]
    std::vector<uint8_t> asleep;
    std::vector<double> still;
    std::vector<int32_t> wake_requests;
    int32_t asleep_count = 0;
    int64_t sleeps = 0, wakes = 0;
    // The mask or the candidates changed since the last pair loop (ForceTarget::asleep_changed).
    bool asleep_changed = true;
    // The awake grains, ascending, for the passes over grains while some sleep; made
    // again after the mask changes (a scan of the mask: ~N bytes).
    std::vector<int32_t> awake_list;
    bool awake_list_stale = true;
    const std::vector<int32_t>& awake_grains() {
        if (awake_list_stale) {
            awake_list.clear();
            for (int32_t i = 0; i < n(); ++i)
                if (!asleep[static_cast<size_t>(i)]) awake_list.push_back(i);
            awake_list_stale = false;
        }
        return awake_list;
    }
    // The grain passes' `only` list: the awake grains while some sleep, else none
    // (every grain, the plain pass).
    struct OnlyList {
        const int32_t* grains = nullptr;
        int32_t count = 0;
        bool listed() const { return grains != nullptr; }
    };
    OnlyList only_awake() {
        if (asleep_count == 0) return {};
        const std::vector<int32_t>& w = awake_grains();
        return {w.data(), static_cast<int32_t>(w.size())};
    }

    // Grain i awake, at rest, with no force for its next half kick.
    void wake(int32_t i) {
        const size_t k = static_cast<size_t>(i);
        if (!sleep_on || !asleep[k]) return;
        asleep[k] = 0;
        still[k] = 0.0;
        asleep_changed = awake_list_stale = true;
        detail::GrainDyn& g = grains.dyn[k];
        g.fx = g.fz = g.tq = 0.0;
        --asleep_count;
        ++wakes;
    }

    Impl(double tree_unit, double d, double m) : scale(1.0 / tree_unit), default_shape(detail::shape_of(d, m)) {
        if (!(tree_unit > 0.0 && std::isfinite(tree_unit)))
            throw InvalidParameter("grain_kernel.tree_unit", format_value(tree_unit), "> 0 [length]");
        require_positive("grain_kernel.diameter", d);
        require_positive("grain_kernel.mass", m);
    }

    int32_t n() const { return grains.size(); }

    // The tight box in tree units, rounded outwards to float.
    detail::FloatBox tight(int32_t i) const {
        const detail::GrainDyn& g = grains.dyn[static_cast<size_t>(i)];
        return detail::tight_box(g.x * scale, g.z * scale, grains.shape[static_cast<size_t>(i)].radius * scale);
    }

    // The stay box [length]: the fat box back in lengths, shrunk by the radius and by
    // kStayMargin tree units (far above the rounding of x * scale), so that a centre
    // inside it has its tight box inside the fat one.
    void refresh_stay(int32_t i) {
        const detail::FloatBox& f = broadphase.fat(i);
        const double r = grains.shape[static_cast<size_t>(i)].radius, eps = detail::kStayMargin / scale;
        grains.stay[static_cast<size_t>(i)] = {f.lo_x / scale + r + eps, f.lo_z / scale + r + eps,
                                               f.hi_x / scale - r - eps, f.hi_z / scale - r - eps};
    }

    [[gnu::noinline]] void check_broadphase(int32_t i) {
        const detail::GrainDyn& g = grains.dyn[static_cast<size_t>(i)];
        if (!(std::isfinite(g.x) && std::isfinite(g.z))) {
            std::ostringstream os;
            os << "grain kernel: non-finite position (" << g.x << ", " << g.z << ") of grain " << i;
            throw SimulationFault(os.str());
        }
        const detail::FloatBox t = tight(i);
        if (!detail::contains(broadphase.fat(i), t)) {
            moved.push_back({i, broadphase.fat(i)});
            const Lead l = lead_steps > 0.0 ? lead(g) : Lead{0.0f, 0.0f};
            broadphase.move(i, t, l.x, l.z);
            refresh_stay(i);
            dirty = true;
            ++tree_version;
        }
    }

    // The lead of a grain re-inserted with velocity (vx, vz) [tree units], as float.
    Lead lead(const detail::GrainDyn& g) const {
        const double k = drift_dt * lead_steps * scale;
        return {static_cast<float>(std::clamp(g.vx * k, -lead_cap, lead_cap)),
                static_cast<float>(std::clamp(g.vz * k, -lead_cap, lead_cap))};
    }

    // The candidate list of the grains as they are now (after re-insertions, additions or a rebuild).
    void ensure_candidates() {
        ensure_broadphase();
        if (!dirty && !candidates.needs_rebuild()) return;
        candidates.update(broadphase, moved, n());
        moved.clear();
        dirty = false;
        asleep_changed = true;
    }

    // The broadphase of the grains as they are now stored, after removals.
    void ensure_broadphase() {
        if (!rebuild_pending) return;
        rebuild_pending = false;
        broadphase.clear();
        for (size_t k = 0; k < pending_anchors.size(); ++k)
            broadphase.add(pending_anchors[k], pending_leads[k].x, pending_leads[k].z);
        pending_anchors.clear();
        pending_leads.clear();
        for (int32_t i = 0; i < n(); ++i) refresh_stay(i);
        moved.clear();
        dirty = true;
    }
};

GrainKernel::GrainKernel(double tree_unit, double diameter, double mass)
    : impl_(std::make_unique<Impl>(tree_unit, diameter, mass)) {}
GrainKernel::~GrainKernel() = default;

int32_t GrainKernel::size() const { return impl_->n(); }

int32_t GrainKernel::add(const detail::GrainDyn& g, double theta, double diameter, double mass) {
    Impl& s = *impl_;
    s.ensure_broadphase();
    const int32_t slot = s.grains.add();
    if (s.sleep_on) {
        s.asleep.push_back(0);
        s.still.push_back(0.0);
        s.awake_list_stale = true;
    }
    s.grains.dyn[static_cast<size_t>(slot)] = g;
    s.grains.theta[static_cast<size_t>(slot)] = theta;
    const detail::GrainShape shape = detail::shape_of(diameter, mass);
    s.grains.set_shape(slot, shape);  // the shape and the lanes' radius column
    if (!(shape == s.default_shape)) s.poly = true;
    s.broadphase.add(s.tight(slot));
    s.refresh_stay(slot);
    s.dirty = true;
    ++s.tree_version;
    s.candidates.invalidate();
    return slot;
}

void GrainKernel::remove_swap(int32_t i) {
    Impl& s = *impl_;
    const int32_t last = s.n() - 1;
    if (i < 0 || i > last)
        throw InvalidParameter("grain_kernel.remove_swap index", std::to_string(i),
                               "a grain index in [0, " + std::to_string(s.n()) + ")");
    if (!s.rebuild_pending) {
        s.pending_anchors.resize(static_cast<size_t>(s.n()));
        s.pending_leads.resize(static_cast<size_t>(s.n()));
        for (int32_t k = 0; k < s.n(); ++k) {
            s.pending_anchors[static_cast<size_t>(k)] = s.broadphase.anchor(k);
            s.pending_leads[static_cast<size_t>(k)] = {s.broadphase.lead_x(k), s.broadphase.lead_z(k)};
        }
        s.rebuild_pending = true;
    }
    // The pairs: i's dropped, last's renamed to i (touching ones kept with their history).
    std::vector<int32_t> to(static_cast<size_t>(s.n()));
    for (int32_t k = 0; k <= last; ++k) to[static_cast<size_t>(k)] = k;
    to[static_cast<size_t>(i)] = -1;
    if (i != last) to[static_cast<size_t>(last)] = i;
    s.candidates.relabel(to);
    s.asleep_changed = true;
    ++s.tree_version;
    // Every slot column: the last slot's elements into slot i, then one slot fewer.
    s.grains.for_each_column([&](const detail::GrainColumn& c, auto& v) {
        std::copy_n(v.begin() + static_cast<std::ptrdiff_t>(static_cast<size_t>(last) * c.stride), c.stride,
                    v.begin() + static_cast<std::ptrdiff_t>(static_cast<size_t>(i) * c.stride));
        v.resize(v.size() - c.stride);
    });
    if (i < last) s.grains.id_of[static_cast<size_t>(i)] = i;  // slot = index
    s.grains.slot_of.pop_back();
    s.pending_anchors[static_cast<size_t>(i)] = s.pending_anchors[static_cast<size_t>(last)];
    s.pending_anchors.pop_back();
    s.pending_leads[static_cast<size_t>(i)] = s.pending_leads[static_cast<size_t>(last)];
    s.pending_leads.pop_back();
    if (s.sleep_on) {
        s.asleep_count -= s.asleep[static_cast<size_t>(i)];
        s.asleep[static_cast<size_t>(i)] = s.asleep[static_cast<size_t>(last)];
        s.still[static_cast<size_t>(i)] = s.still[static_cast<size_t>(last)];
        s.asleep.pop_back();
        s.still.pop_back();
        s.wake_requests.clear();
        s.awake_list_stale = true;
    }
    s.moved.clear();
}

detail::GrainDyn* GrainKernel::dyn() { return impl_->grains.dyn.data(); }
const detail::GrainDyn* GrainKernel::dyn() const { return impl_->grains.dyn.data(); }
double* GrainKernel::theta() { return impl_->grains.theta.data(); }
const double* GrainKernel::theta() const { return impl_->grains.theta.data(); }
const detail::GrainShape* GrainKernel::shapes() const { return impl_->grains.shape.data(); }
bool GrainKernel::polydisperse() const { return impl_->poly; }

void GrainKernel::kick_and_drift(double dt, double gx, double gz, bool pending_kick) {
    Impl& s = *impl_;
    s.ensure_broadphase();
    s.drift_dt = dt;
    detail::DriftStep d;
    d.dt = dt;
    d.inv_mass = s.default_shape.inv_mass;
    d.inv_inertia = s.default_shape.inv_inertia;
    d.weight_x = gx * s.default_shape.mass;
    d.weight_z = gz * s.default_shape.mass;
    d.gravity_x = gx;
    d.gravity_z = gz;
    // No walls: every finite grain is clear of them (the wall list is never read).
    d.floor_clear = -INFINITY;
    d.left_clear = -INFINITY;
    d.right_clear = INFINITY;
    s.near_wall.resize(static_cast<size_t>(s.n()));
    auto left = [&s](int32_t i) { s.check_broadphase(i); };
    // While some grains sleep, the awake ones only (integrator.h's kOnly); with none
    // asleep the plain pass, the same arithmetic.
    const Impl::OnlyList only = s.only_awake();
    with_flags(pending_kick, s.poly, only.listed(), [&](auto pending, auto poly, auto listed) {
        detail::kick_and_drift<decltype(pending)::value, decltype(poly)::value, decltype(listed)::value>(
            s.grains, d, s.near_wall.data(), left, only.grains, only.count);
    });
}

void GrainKernel::finish_kick(double dt) {
    Impl& s = *impl_;
    const Impl::OnlyList only = s.only_awake();
    with_flags(s.poly, only.listed(), [&](auto poly, auto listed) {
        detail::finish_kick<decltype(poly)::value, decltype(listed)::value>(
            s.grains, dt, s.default_shape.inv_mass, s.default_shape.inv_inertia, only.grains, only.count);
    });
}

void GrainKernel::pair_forces(const ContactLawDef& law, double dt, double max_overlap, bool store_forces,
                              KernelEvents& events) {
    Impl& s = *impl_;
    s.ensure_candidates();
    const detail::ForceStep step{law,      s.default_shape.radius, 2.0 * s.default_shape.radius, s.poly, max_overlap,
                                 dt,       0.0 /* no box */,       0.0,   0.0,
                                 PileDef{}.sign_mask_min_pairs,    store_forces};
    Forward forward{events};
    s.force_loop.evaluate(step, detail::ForceTarget<Forward>{s.grains, s.candidates, s.near_wall.data(), 0, forward,
                                                             s.asleep_count > 0 ? s.asleep.data() : nullptr,
                                                             s.asleep_changed});
    // With no grain asleep, every pair was walked (the same arithmetic) and no rule applies.
    if (s.asleep_count == 0) return;
    s.asleep_changed = false;
    // The wake rules of the pairs: a sleeping grain whose contact was born or died,
    // or whose awake partner moves faster than the wake speed (the boundary's
    // contacts, walked this step; a dead one is among the deaths).
    const detail::Pair* const P = s.candidates.pairs().data();
    const uint8_t* const A = s.asleep.data();
    auto changed = [&](uint32_t k) {
        if (A[P[k].i]) s.wake_requests.push_back(P[k].i);
        if (A[P[k].j]) s.wake_requests.push_back(P[k].j);
    };
    for (const uint32_t k : s.force_loop.born()) changed(k);
    for (const uint32_t k : s.force_loop.died()) changed(k);
    const detail::GrainDyn* const G = s.grains.dyn.data();
    for (const uint32_t k : s.force_loop.boundary()) {
        const int32_t i = P[k].i, j = P[k].j, awake = A[i] ? j : i;
        const double v2 = G[awake].vx * G[awake].vx + G[awake].vz * G[awake].vz;
        if (v2 > s.wake_speed2) s.wake_requests.push_back(A[i] ? i : j);
    }
}

void GrainKernel::restore_contacts(const std::vector<KernelContact>& contacts) {
    Impl& s = *impl_;
    s.ensure_candidates();
    detail::Pair* const P = s.candidates.pair_data();
    detail::PairFormation* const PF = s.candidates.formation_data();
    for (const KernelContact& c : contacts) {
        const std::string name = "configuration contact " + std::to_string(c.i) + "-" + std::to_string(c.j);
        if (!(c.i >= 0 && c.i < c.j && c.j < s.n()))
            throw InvalidParameter(name, "grain indices " + std::to_string(c.i) + ", " + std::to_string(c.j),
                                   "0 <= i < j < " + std::to_string(s.n()));
        const size_t k = s.candidates.find(c.i, c.j);
        if (k == s.candidates.size())
            throw InvalidParameter(name, "two grains whose fat boxes do not overlap", "a touching pair");
        P[k].touching = 1;
        P[k].zeta = c.zeta;
        P[k].sliding = c.sliding ? 1 : 0;
        PF[k].formed_step = c.formed_step;
        PF[k].formed_order = c.formed_order;
        PF[k].fn = c.fn;
        PF[k].ft = c.ft;
    }
    s.candidates.reindex();
    s.asleep_changed = true;
}

void GrainKernel::enable_sleep(double speed, double time, double wake_speed) {
    Impl& s = *impl_;
    if (!(speed > 0.0 && std::isfinite(speed)))
        throw InvalidParameter("grain_kernel.sleep speed", format_value(speed), "> 0 [length/time]");
    if (!(time > 0.0 && std::isfinite(time)))
        throw InvalidParameter("grain_kernel.sleep time", format_value(time), "> 0 [time]");
    if (!(wake_speed >= speed && std::isfinite(wake_speed)))
        throw InvalidParameter("grain_kernel.sleep wake_speed", format_value(wake_speed),
                               ">= the sleep speed " + format_value(speed) + " [length/time]");
    s.sleep_speed2 = speed * speed;
    s.wake_speed2 = wake_speed * wake_speed;
    s.sleep_time = time;
    if (s.sleep_on) return;
    s.sleep_on = true;
    s.awake_list_stale = true;
    s.asleep.assign(static_cast<size_t>(s.n()), 0);
    s.still.assign(static_cast<size_t>(s.n()), 0.0);
}

bool GrainKernel::sleep_enabled() const { return impl_->sleep_on; }

void GrainKernel::request_wake(int32_t i) {
    Impl& s = *impl_;
    if (s.sleep_on && s.asleep[static_cast<size_t>(i)]) s.wake_requests.push_back(i);
}

void GrainKernel::wake(int32_t i) { impl_->wake(i); }

void GrainKernel::wake_all() {
    Impl& s = *impl_;
    if (!s.sleep_on) return;
    for (int32_t i = 0; i < s.n(); ++i) s.wake(i);
    s.wake_requests.clear();
}

void GrainKernel::update_sleep(double dt) {
    Impl& s = *impl_;
    if (!s.sleep_on) return;
    for (const int32_t i : s.wake_requests) s.wake(i);
    s.wake_requests.clear();
    detail::GrainDyn* const G = s.grains.dyn.data();
    const detail::GrainShape* const SH = s.grains.shape.data();
    uint8_t* const A = s.asleep.data();
    double* const T = s.still.data();
    const double v2max = s.sleep_speed2, t_sleep = s.sleep_time;
    // The awake grains (all of them while none sleeps). A sleeping grain's force
    // (what its awake partners and the host's contacts added: its sleeping pairs were
    // skipped) is no one's: the kicks skip it, and wake() zeroes it.
    const Impl::OnlyList only = s.only_awake();  // taken before any grain falls asleep below
    const int32_t count = only.listed() ? only.count : s.n();
    for (int32_t k = 0; k < count; ++k) {
        const int32_t i = only.listed() ? only.grains[k] : k;
        detail::GrainDyn& g = G[i];
        const double rim = SH[i].radius * g.om;
        if (g.vx * g.vx + g.vz * g.vz < v2max && rim * rim < v2max) {
            T[i] += dt;
            if (T[i] >= t_sleep) {
                A[i] = 1;
                s.asleep_changed = s.awake_list_stale = true;
                g.vx = g.vz = g.om = 0.0;
                g.fx = g.fz = g.tq = 0.0;
                ++s.asleep_count;
                ++s.sleeps;
            }
        } else {
            T[i] = 0.0;
        }
    }
}

bool GrainKernel::asleep(int32_t i) const {
    const Impl& s = *impl_;
    return s.sleep_on && s.asleep[static_cast<size_t>(i)] != 0;
}
int32_t GrainKernel::asleep_count() const { return impl_->asleep_count; }
int64_t GrainKernel::sleeps_total() const { return impl_->sleeps; }
int64_t GrainKernel::wakes_total() const { return impl_->wakes; }

void GrainKernel::set_motion_lead(double steps, double cap) {
    Impl& s = *impl_;
    if (!(steps >= 0.0 && steps <= 1.0e6))
        throw InvalidParameter("grain_kernel.motion_lead steps", format_value(steps), "in [0, 1e6] grain steps");
    if (!(cap > 0.0 && std::isfinite(cap)))
        throw InvalidParameter("grain_kernel.motion_lead cap", format_value(cap), "> 0 [length]");
    s.lead_steps = steps;
    s.lead_cap = cap * s.scale;
    // A leading box gains its partners ahead several at a time: rows with kLeadSlack
    // holes outgrow their spans (and force a merge of the whole list) less often.
    s.candidates.set_row_slack(steps > 0.0 ? kLeadSlack : detail::CandidateList::kRowSlack);
}

int64_t GrainKernel::reinsertions() const { return impl_->broadphase.moves(); }
uint64_t GrainKernel::tree_version() const { return impl_->tree_version; }

std::array<float, 4> GrainKernel::fat_box(int32_t i) {
    Impl& s = *impl_;
    s.ensure_broadphase();
    const detail::FloatBox& f = s.broadphase.fat(i);
    return {f.lo_x, f.lo_z, f.hi_x, f.hi_z};
}

void GrainKernel::query(double lo_x, double lo_z, double hi_x, double hi_z, std::vector<int32_t>& out) {
    Impl& s = *impl_;
    s.ensure_broadphase();
    const detail::FloatBox lo = detail::tight_box(lo_x * s.scale, lo_z * s.scale, 0.0);
    const detail::FloatBox hi = detail::tight_box(hi_x * s.scale, hi_z * s.scale, 0.0);
    out.clear();
    s.broadphase.query({lo.lo_x, lo.lo_z, hi.hi_x, hi.hi_z}, out);
    std::sort(out.begin(), out.end());
}

const std::vector<detail::Pair>& GrainKernel::pairs() const { return impl_->candidates.pairs(); }
const std::vector<detail::PairFormation>& GrainKernel::formation() const { return impl_->candidates.formation(); }
detail::PairFormation* GrainKernel::formation_data() { return impl_->candidates.formation_data(); }

}  // namespace arches
