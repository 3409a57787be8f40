// Per-tap table, configuration frames, LAMMPS and VTK snapshots.
#include "arches/run_outputs.h"
#include "arches/byte_codec.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace arches {
namespace {

std::string g17(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

}  // namespace

std::string tap_table_header() {
    return "tap,recorded,capped,start_step,settle_steps,settle_time,phi,kinetic_energy,centre_of_mass_z,"
           "column_height,contacts,wall_contacts,mean_coordination,rattlers,sliding_contacts,births,deaths,"
           "contacts_kept,max_net_force,max_speed,max_overlap,mean_normal_force,psi6,crystalline_fraction,floor_normal,"
           "floor_shear,left_wall_normal,left_wall_shear,right_wall_normal,right_wall_shear\n";
}

std::string tap_table_row(const TapRecord& r) {
    std::ostringstream os;
    os << r.tap << ',' << (r.recorded ? 1 : 0) << ',' << (r.capped ? 1 : 0) << ',' << r.start_step << ','
       << r.settle_steps << ',' << g17(r.settle_time) << ',' << g17(r.phi) << ',' << g17(r.kinetic_energy) << ','
       << g17(r.centre_of_mass_z) << ',' << g17(r.column_height) << ',' << r.contacts << ',' << r.wall_contacts
       << ',' << g17(r.mean_coordination) << ',' << r.rattlers << ',' << r.sliding_contacts << ',' << r.births
       << ',' << r.deaths << ',' << r.contacts_kept << ',' << g17(r.max_net_force) << ',' << g17(r.max_speed)
       << ',' << g17(r.max_overlap) << ',' << g17(r.mean_normal_force) << ',' << g17(r.psi6) << ','
       << g17(r.crystalline_fraction) << ',' << g17(r.floor_normal) << ',' << g17(r.floor_shear) << ','
       << g17(r.left_wall_normal) << ',' << g17(r.left_wall_shear) << ',' << g17(r.right_wall_normal) << ','
       << g17(r.right_wall_shear) << '\n';
    return os.str();
}

std::string configuration_frame(int32_t point, int32_t tap, double gamma, const Configuration& c) {
    // A monodisperse frame is version 1; a polydisperse one is version 2, whose
    // grain rows add the diameter and the mass (so monodisperse files keep their bytes).
    validate_sizes(c);
    const bool sized = !c.diameters.empty();
    detail::ByteWriter out;
    out.reserve(72 + (sized ? 64 : 48) * c.grains.size() + 96 * c.contacts.size());
    out.put_raw(sized ? "ARCHCFG2" : "ARCHCFG1", 8);
    out.put<int32_t>(point);
    out.put<int32_t>(tap);
    out.put<int64_t>(c.step);
    out.put<double>(c.time);
    out.put<double>(gamma);
    out.put<double>(c.box_width);
    out.put<double>(c.box_z);
    out.put<double>(c.grain_diameter);
    out.put<int32_t>(static_cast<int32_t>(c.grains.size()));
    out.put<int32_t>(static_cast<int32_t>(c.contacts.size()));
    for (size_t i = 0; i < c.grains.size(); ++i) {
        const GrainState& g = c.grains[i];
        for (double v : {g.x, g.z, g.theta, g.vx, g.vz, g.omega}) out.put<double>(v);
        if (sized) {
            out.put<double>(c.diameters[i]);
            out.put<double>(c.masses[i]);
        }
    }
    for (const ContactState& k : c.contacts) {
        out.put<int32_t>(k.i);
        out.put<int32_t>(k.j);
        for (double v : {k.px, k.pz, k.nx, k.nz, k.overlap, k.zeta, k.normal_force, k.tangential_force})
            out.put<double>(v);
        out.put<int64_t>(k.formed_step);
        out.put<uint64_t>(k.formed_order);
        out.put<uint8_t>(k.sliding ? 1 : 0);
        out.pad(7);
    }
    return out.take();
}

std::string lammps_dump_frame(int32_t tap, const Configuration& c) {
    std::ostringstream os;
    double top = c.box_z;
    const double d_max = largest_diameter(c);
    for (const GrainState& g : c.grains) top = std::max(top, g.z + d_max);
    os << "ITEM: TIMESTEP\n" << tap << "\nITEM: NUMBER OF ATOMS\n" << c.grains.size()
       << "\nITEM: BOX BOUNDS ff ff pp\n0 " << g17(c.box_width) << '\n' << g17(c.box_z) << ' ' << g17(top)
       << "\n-0.5 0.5\nITEM: ATOMS id type x y z radius vx vy vz omegaz theta contacts\n";
    std::vector<int> count(c.grains.size(), 0);
    for (const ContactState& k : c.contacts) {
        ++count[static_cast<size_t>(k.i)];
        if (!is_wall(k.j)) ++count[static_cast<size_t>(k.j)];
    }
    for (size_t i = 0; i < c.grains.size(); ++i) {
        const GrainState& g = c.grains[i];
        // LAMMPS' 2D plane is x-y: our vertical z is written as y.
        os << i + 1 << " 1 " << g17(g.x) << ' ' << g17(g.z) << " 0 " << g17(radius_of(c, i)) << ' ' << g17(g.vx) << ' '
           << g17(g.vz) << " 0 " << g17(g.omega) << ' ' << g17(g.theta) << ' ' << count[i] << '\n';
    }
    return os.str();
}

std::string vtk_polydata(int32_t tap, const Configuration& c) {
    std::ostringstream os;
    const size_t n = c.grains.size();
    os << "# vtk DataFile Version 3.0\narches tap " << tap << " step " << c.step << "\nASCII\nDATASET POLYDATA\nPOINTS "
       << n << " double\n";
    for (const GrainState& g : c.grains) os << g17(g.x) << ' ' << g17(g.z) << " 0\n";
    os << "VERTICES " << n << ' ' << 2 * n << '\n';
    for (size_t i = 0; i < n; ++i) os << "1 " << i << '\n';
    os << "POINT_DATA " << n << "\nSCALARS radius double 1\nLOOKUP_TABLE default\n";
    for (size_t i = 0; i < n; ++i) os << g17(radius_of(c, i)) << '\n';
    os << "SCALARS omega double 1\nLOOKUP_TABLE default\n";
    for (const GrainState& g : c.grains) os << g17(g.omega) << '\n';
    os << "VECTORS velocity double\n";
    for (const GrainState& g : c.grains) os << g17(g.vx) << ' ' << g17(g.vz) << " 0\n";
    return os.str();
}

void AppendFile::open(const std::string& path, uint64_t keep_bytes) {
    path_ = path;
    std::error_code ec;
    if (std::filesystem::exists(path, ec)) {
        const uint64_t have = std::filesystem::file_size(path, ec);
        if (have < keep_bytes)
            throw std::runtime_error(path + ": shorter (" + std::to_string(have) + " bytes) than its checkpoint says (" +
                                     std::to_string(keep_bytes) + ")");
        std::filesystem::resize_file(path, keep_bytes, ec);
        if (ec) throw std::runtime_error(path + ": cannot truncate: " + ec.message());
    } else if (keep_bytes != 0) {
        throw std::runtime_error(path + ": missing, but the checkpoint expects " + std::to_string(keep_bytes) + " bytes");
    }
    out_.open(path, std::ios::binary | std::ios::app);
    if (!out_) throw std::runtime_error(path + ": cannot open for writing: " + std::strerror(errno));
    size_ = keep_bytes;
}

void AppendFile::append(const std::string& bytes) {
    errno = 0;
    out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out_.flush();
    if (!out_) {
        // A full disk (ENOSPC, EFBIG) can take part of `bytes`: cut the file back
        // to its last whole append (a row, a frame), so that it stays readable.
        const int err = errno;
        out_.close();
        std::error_code ec;
        std::filesystem::resize_file(path_, size_, ec);
        throw std::runtime_error(path_ + ": write failed: " + (err != 0 ? std::strerror(err) : "stream error"));
    }
    size_ += bytes.size();
}

}  // namespace arches
