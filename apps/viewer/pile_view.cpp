#include "pile_view.h"

#include <algorithm>
#include <cmath>

#include "arches/arch_finder.h"
#include "arches/stress.h"
#include "arches/supports.h"

namespace arches::viewer {

namespace {

// A blue-white-red ramp for s in [0, 1].
Rgba ramp(double s) {
    s = std::clamp(s, 0.0, 1.0);
    const double r = s < 0.5 ? 2.0 * s : 1.0, b = s < 0.5 ? 1.0 : 2.0 * (1.0 - s);
    const double g = s < 0.5 ? 2.0 * s : 2.0 * (1.0 - s);
    return {static_cast<uint8_t>(40 + 215 * r), static_cast<uint8_t>(40 + 200 * g), static_cast<uint8_t>(40 + 215 * b),
            255};
}

// Distinct colours for arches (by index), grey for grains in no arch.
const Rgba kPalette[] = {{230, 85, 13, 255},  {49, 130, 189, 255}, {49, 163, 84, 255},  {117, 107, 177, 255},
                         {214, 39, 40, 255},  {188, 189, 34, 255}, {23, 190, 207, 255}, {227, 119, 194, 255}};
Rgba arch_colour(int32_t arch) { return arch < 0 ? Rgba{150, 150, 150, 255} : kPalette[arch % 8]; }

const Rgba kWall{220, 220, 220, 255};

ImU32 to_imgui(Rgba c) { return IM_COL32(c.r, c.g, c.b, c.a); }

}  // namespace

void ColourScale::update(double target) {
    if (fixed || !(target > 0.0)) return;
    value = value > 0.0 ? value + rate * (target - value) : target;
}

WorldRect pile_extent(const Configuration& c, const std::vector<b2Body*>& boxes) {
    double top = 0.0;
    for (const GrainState& g : c.grains) top = std::max(top, g.z);
    return fit_extent(c.box_width, top, boxes);
}

WorldRect fit_extent(double box_width, double top_z, const std::vector<b2Body*>& boxes) {
    double top = std::max(4.0, top_z + 1.0);
    for (const b2Body* b : boxes) top = std::max<double>(top, b->GetPosition().y + 1.5);
    const double margin = 0.5;
    return {-margin, box_width + margin, -margin, top};
}

template <class Value>
std::vector<Rgba> grain_colours(ColourBy by, const std::vector<Value>& values, ColourScale& scale) {
    std::vector<Rgba> fill(values.size());
    if (by == ColourBy::ArchMembership) {
        for (size_t i = 0; i < values.size(); ++i) fill[i] = arch_colour(static_cast<int32_t>(values[i]));
        return fill;
    }
    if (by == ColourBy::Speed) {
        for (size_t i = 0; i < values.size(); ++i) fill[i] = ramp(values[i] / kSpeedScaleRed);
        return fill;
    }
    std::vector<double> traces;
    traces.reserve(values.size());
    for (const Value v : values)
        if (v > 0) traces.push_back(v);  // grains in flight carry none
    if (!traces.empty()) {
        const size_t k = std::min((traces.size() * 95) / 100, traces.size() - 1);
        std::nth_element(traces.begin(), traces.begin() + static_cast<std::ptrdiff_t>(k), traces.end());
        scale.update(traces[k]);
    }
    const double hi_trace = scale.value > 0.0 ? scale.value : 1.0;
    for (size_t i = 0; i < values.size(); ++i) fill[i] = ramp(values[i] / hi_trace);
    return fill;
}
template std::vector<Rgba> grain_colours(ColourBy, const std::vector<double>&, ColourScale&);
template std::vector<Rgba> grain_colours(ColourBy, const std::vector<float>&, ColourScale&);

void add_grain_disk(TriangleBatch& batch, float px, float py, float r, Rgba fill) {
    // Fewer segments for small disks: 8 below 3 px, up to 24 above 12 px.
    const int segments = std::clamp(static_cast<int>(2.0f * r), 8, 24);
    const bool outline = r >= 3.0f;  // a dark rim one pixel wide
    if (outline) batch.add_disk(px, py, r, {20, 20, 20, 255}, segments);
    batch.add_disk(px, py, outline ? r - 1.0f : r, fill, segments);
}

void add_grain_points(TriangleBatch& batch, const std::vector<ScreenDisk>& disks) {
    batch.begin_point_pass();
    for (const ScreenDisk& d : disks)
        if (d.r >= 3.0f) batch.add_round_point(d.x, d.y, d.r, {20, 20, 20, 255});
    batch.begin_point_pass();
    for (const ScreenDisk& d : disks) batch.add_round_point(d.x, d.y, d.r >= 3.0f ? d.r - 1.0f : d.r, d.fill);
}

void draw_bodies(TriangleBatch& batch, const WorldToScreen& view, const std::vector<b2Body*>& bodies) {
    auto at = [&](const b2Body* b, const b2Vec2& local) {
        const b2Vec2 w = b->GetWorldPoint(local);
        return view.to_screen(w.x, w.y);
    };
    const float scale = static_cast<float>(view.pixels_per_length());
    for (const b2Body* b : bodies) {
        for (const b2Fixture* f = b->GetFixtureList(); f; f = f->GetNext()) {
            if (f->GetType() == b2Shape::e_polygon) {
                const auto* poly = static_cast<const b2PolygonShape*>(f->GetShape());
                float pts[2 * b2_maxPolygonVertices];
                for (int v = 0; v < poly->m_count; ++v) {
                    const ImVec2 p = at(b, poly->m_vertices[v]);
                    pts[2 * v] = p.x;
                    pts[2 * v + 1] = p.y;
                }
                batch.add_convex(pts, poly->m_count, {120, 80, 40, 255});
                for (int v = 0; v < poly->m_count; ++v) {
                    const int u = (v + 1) % poly->m_count;
                    batch.add_segment(pts[2 * v], pts[2 * v + 1], pts[2 * u], pts[2 * u + 1], 2.0f,
                                      {250, 250, 250, 255});
                }
            } else if (f->GetType() == b2Shape::e_chain || f->GetType() == b2Shape::e_edge) {
                for (int32 k = 0; k < f->GetShape()->GetChildCount(); ++k) {
                    b2EdgeShape edge;
                    if (f->GetType() == b2Shape::e_chain)
                        static_cast<const b2ChainShape*>(f->GetShape())->GetChildEdge(&edge, k);
                    else
                        edge = *static_cast<const b2EdgeShape*>(f->GetShape());
                    const ImVec2 a = at(b, edge.m_vertex1), c = at(b, edge.m_vertex2);
                    batch.add_segment(a.x, a.y, c.x, c.y, 3.0f, kWall);
                }
            } else if (f->GetType() == b2Shape::e_circle) {
                const auto* circle = static_cast<const b2CircleShape*>(f->GetShape());
                const ImVec2 p = at(b, circle->m_p);
                add_grain_disk(batch, p.x, p.y, circle->m_radius * scale, {255, 255, 255, 255});
            }
        }
    }
}

void draw_pile(TriangleBatch& batch, const WorldToScreen& view, double top, const Configuration& c,
               const std::vector<b2Body*>& boxes, const ViewOptions& o, ColourScale& scale_) {
    const double scale = view.pixels_per_length();
    auto sx = [&](double x) { return view.to_screen(x, 0.0).x; };
    auto sy = [&](double z) { return view.to_screen(0.0, z).y; };

    // Box: floor and side walls, moved with the box during a tap.
    batch.add_segment(sx(0), sy(c.box_z), sx(c.box_width), sy(c.box_z), 3.0f, kWall);
    batch.add_segment(sx(0), sy(c.box_z), sx(0), sy(top), 3.0f, kWall);
    batch.add_segment(sx(c.box_width), sy(c.box_z), sx(c.box_width), sy(top), 3.0f, kWall);

    const Supports supports = find_supports(c);
    const ArchStructure arches = find_arches(c, supports);
    std::vector<double> values(c.grains.size());
    if (o.colour == ColourBy::StressTrace) {
        const std::vector<StressTensor> sigma = grain_stresses(c);
        for (size_t i = 0; i < sigma.size(); ++i) values[i] = sigma[i].trace();
    } else if (o.colour == ColourBy::ArchMembership) {
        for (size_t i = 0; i < c.grains.size(); ++i) values[i] = arches.arch_of_grain[i];
    } else {
        for (size_t i = 0; i < c.grains.size(); ++i) values[i] = std::hypot(c.grains[i].vx, c.grains[i].vz);
    }
    const std::vector<Rgba> fill = grain_colours(o.colour, values, scale_);
    std::vector<ScreenDisk> disks(c.grains.size());
    for (size_t i = 0; i < c.grains.size(); ++i)
        disks[i] = {sx(c.grains[i].x), sy(c.grains[i].z), static_cast<float>(radius_of(c, i) * scale), fill[i]};
    add_grain_points(batch, disks);
    draw_contact_overlays(batch, view, c, arches, o);
    draw_bodies(batch, view, boxes);
}

void draw_contact_overlays(TriangleBatch& batch, const WorldToScreen& view, const Configuration& c,
                           const ArchStructure& arches, const ViewOptions& o) {
    auto sx = [&](double x) { return view.to_screen(x, 0.0).x; };
    auto sy = [&](double z) { return view.to_screen(0.0, z).y; };
    const float R = static_cast<float>(0.5 * c.grain_diameter * view.pixels_per_length());
    if (o.show_forces) {
        double sum = 0.0;
        int64_t n = 0;
        for (const ContactState& k : c.contacts)
            if (k.normal_force > 0.0) {
                sum += k.normal_force;
                ++n;
            }
        const double mean = n > 0 ? sum / static_cast<double>(n) : 1.0;
        for (const ContactState& k : c.contacts) {
            if (!(k.normal_force > 0.0)) continue;
            const float w = static_cast<float>(std::min(0.8 * R, o.force_width * R * k.normal_force / mean));
            if (w < 0.3f) continue;
            const float bx = k.j >= 0 ? sx(c.grains[k.j].x) : sx(k.px), by = k.j >= 0 ? sy(c.grains[k.j].z) : sy(k.pz);
            batch.add_segment(sx(c.grains[k.i].x), sy(c.grains[k.i].z), bx, by, w, {10, 10, 10, 200});
        }
    }
    if (o.show_arches) {
        for (size_t k = 0; k < c.contacts.size(); ++k) {
            if (!arches.is_msc[k]) continue;
            const ContactState& m = c.contacts[k];
            batch.add_segment(sx(c.grains[m.i].x), sy(c.grains[m.i].z), sx(c.grains[m.j].x), sy(c.grains[m.j].z),
                              std::max(2.0f, 0.25f * R), {255, 230, 0, 255});
        }
    }
}

void draw_legend(const ViewOptions& o, const ColourScale& scale) {
    ImGui::SetNextWindowPos(ImVec2(10, 680), ImGuiCond_FirstUseEver);  // below the panel, file controls included
    ImGui::SetNextWindowSize(ImVec2(300, 0), ImGuiCond_FirstUseEver);
    ImGui::Begin("legend");
    ImDrawList* list = ImGui::GetWindowDrawList();
    const ImVec2 p = ImGui::GetCursorScreenPos();
    const float w = ImGui::GetContentRegionAvail().x, h = 14.0f;
    if (o.colour != ColourBy::ArchMembership) {
        const int steps = 32;
        for (int k = 0; k < steps; ++k) {
            const float a = w * k / steps, b = w * (k + 1) / steps;
            list->AddRectFilled(ImVec2(p.x + a, p.y), ImVec2(p.x + b, p.y + h), to_imgui(ramp((k + 0.5) / steps)));
        }
        ImGui::Dummy(ImVec2(w, h));
        if (o.colour == ColourBy::StressTrace)
            ImGui::Text("Tr sigma: 0 ... %.3g mg/d%s", scale.value, scale.fixed ? " (fixed)" : "");
        else
            ImGui::Text("speed: 0 ... %.2g sqrt(gd)", kSpeedScaleRed);
    } else {
        for (int k = 0; k < 8; ++k)
            list->AddRectFilled(ImVec2(p.x + w * k / 9, p.y), ImVec2(p.x + w * (k + 1) / 9 - 2, p.y + h),
                                to_imgui(kPalette[k]));
        list->AddRectFilled(ImVec2(p.x + w * 8 / 9, p.y), ImVec2(p.x + w, p.y + h), to_imgui(arch_colour(-1)));
        ImGui::Dummy(ImVec2(w, h));
        ImGui::Text("arch index mod 8; grey: in no arch");
    }
    if (o.show_forces) ImGui::Text("force line: %.2f R at the mean F_n", o.force_width);
    ImGui::End();
}

}  // namespace arches::viewer
