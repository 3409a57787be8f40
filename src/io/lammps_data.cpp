// LAMMPS data files (atom_style sphere, 2D) of a configuration: writer and
// reader (format, axes and units in arches/lammps_data.h).
#include "arches/lammps_data.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "arches/checkpoint.h"
#include "arches/errors.h"

namespace arches {
namespace {

constexpr int64_t kMaxAtoms = 100000000;      // as configurations.bin's reader
constexpr double kDiameterTolerance = 1e-12;  // relative: 13 significant digits or more pass

std::string g17(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

// ---- writer ----

std::string one_line(std::string s) {
    std::replace(s.begin(), s.end(), '\n', ' ');
    std::replace(s.begin(), s.end(), '\r', ' ');
    return s;
}

// ---- reader ----

class DataFileReader {
public:
    DataFileReader(std::string path, const PileDef& pile, double floor_y) : path_(std::move(path)), pile_(pile) {
        config_.box_width = pile.box_width;
        config_.box_z = floor_y;
        config_.grain_diameter = pile.grain_diameter;
        config_.grain_mass = pile.grain_mass;
    }

    Configuration read() {
        std::ifstream in(path_, std::ios::binary);
        if (!in) throw std::runtime_error(path_ + ": cannot open LAMMPS data file: " + std::strerror(errno));
        std::string line;
        int64_t last = 0;  // number of the last line read
        while (std::getline(in, line)) {
            ++last;
            if (!line.empty() && line.back() == '\r') line.pop_back();
            if (last == 1) continue;  // the title line, whatever it says
            take(last, line);
        }
        if (last == 0)
            throw std::runtime_error(path_ + ": empty file: expected a LAMMPS data file (a title line, 'N atoms', "
                                             "the box lines and an Atoms section)");
        if (!atoms_seen_)
            fail(last, "end of the file without an Atoms section: expected 'Atoms # sphere' and " +
                           (atoms_ ? std::to_string(*atoms_) : std::string("N")) + " atom lines after the header");
        end_section(last, "the end of the file");
        // Monosized (every diameter the pile's): the pile's mass, whatever the density
        // says (gen_data.py and other tools write their own). Otherwise every grain
        // its own diameter and the mass read_data gives it, density 4/3 pi r^3.
        const double d = pile_.grain_diameter;
        const bool sized = std::any_of(diameter_.begin(), diameter_.end(),
                                       [d](double v) { return !(std::fabs(v - d) <= kDiameterTolerance * d); });
        if (sized) {
            config_.diameters = diameter_;
            config_.masses.resize(diameter_.size());
            for (size_t i = 0; i < diameter_.size(); ++i)
                config_.masses[i] = density_[i] * M_PI * diameter_[i] * diameter_[i] * diameter_[i] / 6.0;
        }
        return std::move(config_);
    }

private:
    enum class Section { Header, Atoms, Velocities, Skipped };

    [[noreturn]] void fail(int64_t line, const std::string& what) const {
        throw std::runtime_error(path_ + ": line " + std::to_string(line) + ": " + what);
    }

    static std::vector<std::string_view> split(std::string_view s) {
        std::vector<std::string_view> out;
        size_t i = 0;
        while (i < s.size()) {
            while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
            const size_t b = i;
            while (i < s.size() && s[i] != ' ' && s[i] != '\t') ++i;
            if (i > b) out.push_back(s.substr(b, i - b));
        }
        return out;
    }
    static std::string join(const std::vector<std::string_view>& t, size_t from = 0) {
        std::string s;
        for (size_t k = from; k < t.size(); ++k) (s += k > from ? " " : "") += std::string(t[k]);
        return s;
    }
    static bool starts_numeric(std::string_view t) {
        const char c = t[0];
        return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
    }

    double number(int64_t line, std::string_view tok, const char* what) const {
        double v = 0.0;
        const char* b = tok.data();
        if (!tok.empty() && *b == '+') ++b;  // from_chars takes no '+'; read_data does
        const auto r = std::from_chars(b, tok.data() + tok.size(), v);
        if (r.ec != std::errc() || r.ptr != tok.data() + tok.size() || !std::isfinite(v))
            fail(line, std::string(what) + " '" + std::string(tok) + "': expected a finite number");
        return v;
    }
    int64_t integer(int64_t line, std::string_view tok, const char* what) const {
        int64_t v = 0;
        const char* b = tok.data();
        if (!tok.empty() && *b == '+') ++b;
        const auto r = std::from_chars(b, tok.data() + tok.size(), v);
        if (r.ec != std::errc() || r.ptr != tok.data() + tok.size())
            fail(line, std::string(what) + " '" + std::string(tok) + "': expected an integer");
        return v;
    }

    void take(int64_t line, const std::string& text) {
        const size_t hash = text.find('#');
        const std::string_view body = std::string_view(text).substr(0, hash);
        const std::string comment = hash == std::string::npos ? "" : join(split(std::string_view(text).substr(hash + 1)));
        const std::vector<std::string_view> t = split(body);
        if (t.empty()) return;
        if (!starts_numeric(t[0])) return section(line, join(t), comment);
        switch (section_) {
            case Section::Header: return header(line, t);
            case Section::Atoms: return atom(line, t);
            case Section::Velocities: return velocity(line, t);
            case Section::Skipped: return;
        }
    }

    void header(int64_t line, const std::vector<std::string_view>& t) {
        const std::string words = join(t, 1);
        const std::string box_words = t.size() == 4 ? join(t, 2) : "";
        if (box_words == "xlo xhi" || box_words == "ylo yhi" || box_words == "zlo zhi") {
            const double lo = number(line, t[0], "box lower bound"), hi = number(line, t[1], "box upper bound");
            if (!(lo < hi)) fail(line, "box '" + join(t) + "': expected lo < hi");
            double* b = box_words[0] == 'x' ? xbox_ : box_words[0] == 'y' ? ybox_ : zbox_;
            b[0] = lo, b[1] = hi;
            return;
        }
        if (t.size() == 6 && join(t, 3) == "xy xz yz") {
            for (int k = 0; k < 3; ++k)
                if (number(line, t[k], "tilt factor") != 0.0)
                    fail(line, "tilt '" + join(t) + "': expected 0 0 0 (an orthogonal box: side walls are planes x = const)");
            return;
        }
        const bool is_count = t.size() >= 2 && std::all_of(t.begin() + 1, t.end(), [](std::string_view w) {
            return std::all_of(w.begin(), w.end(), [](char c) { return (c >= 'a' && c <= 'z') || c == '/'; });
        });
        if (!is_count)
            fail(line, "'" + join(t) + "' is not a header line: expected 'N atoms', 'N atom types', "
                       "'lo hi xlo xhi' (ylo yhi, zlo zhi) or a section keyword (Atoms)");
        const int64_t n = integer(line, t[0], (words + " count").c_str());
        if (words == "atoms") {
            if (n < 1 || n > kMaxAtoms)
                fail(line, "'" + join(t) + "': expected 1.." + std::to_string(kMaxAtoms) + " atoms");
            atoms_ = n;
            atoms_line_ = line;
        } else if (words == "atom types") {
            if (n < 1) fail(line, "'" + join(t) + "': expected at least 1 atom type");
            types_ = n;
        } else if (n != 0) {
            fail(line, "'" + join(t) + "': expected 0 " + words + " (a file of disks, atom_style sphere, has none)");
        }
    }

    void section(int64_t line, const std::string& keyword, const std::string& comment) {
        end_section(line, "'" + keyword + "'");
        if (keyword == "Atoms") {
            if (atoms_seen_) fail(line, "a second Atoms section (the first begins on line " + std::to_string(atoms_begin_) + ")");
            if (!atoms_) fail(line, "Atoms section before an 'N atoms' header line: expected the header to give N");
            if (!types_) fail(line, "Atoms section before an 'N atom types' header line: expected the header to give it");
            if (!comment.empty() && comment != "sphere")
                fail(line, "'Atoms # " + comment + "': expected atom_style sphere ('Atoms # sphere' or no comment: "
                           "atom-ID atom-type diameter density x y z)");
            config_.grains.assign(static_cast<size_t>(*atoms_), GrainState{0.0, 0.0, 0.0, 0.0, 0.0, 0.0});
            atom_line_.assign(static_cast<size_t>(*atoms_), 0);
            diameter_.assign(static_cast<size_t>(*atoms_), 0.0);
            density_.assign(static_cast<size_t>(*atoms_), 0.0);
            velocity_line_.assign(static_cast<size_t>(*atoms_), 0);
            atoms_seen_ = true;
            atoms_begin_ = line;
            section_ = Section::Atoms;
        } else if (keyword == "Velocities") {
            if (!atoms_seen_) fail(line, "Velocities section before the Atoms section: expected Atoms first (as read_data)");
            if (velocities_seen_)
                fail(line, "a second Velocities section (the first begins on line " + std::to_string(velocities_begin_) + ")");
            velocities_seen_ = true;
            velocities_begin_ = line;
            section_ = Section::Velocities;
        } else if (keyword == "Masses" || keyword == "Atom Type Labels" ||
                   (keyword.size() > 7 && keyword.compare(keyword.size() - 7, 7, " Coeffs") == 0)) {
            section_ = Section::Skipped;
        } else {
            fail(line, "unknown section '" + keyword + "': expected Atoms, Velocities, Masses or a '... Coeffs' section");
        }
        count_ = 0;
    }

    // Leaving the current section at `line` (a keyword or the end of the file).
    void end_section(int64_t line, const std::string& what) {
        const bool atoms = section_ == Section::Atoms, vel = section_ == Section::Velocities;
        if ((atoms || vel) && count_ < *atoms_)
            fail(line, std::string(atoms ? "Atoms" : "Velocities") + " section (from line " +
                           std::to_string(atoms ? atoms_begin_ : velocities_begin_) + ") ends at " + what + " after " +
                           std::to_string(count_) + " of " + std::to_string(*atoms_) + " lines: expected one per atom ('" +
                           std::to_string(*atoms_) + " atoms' on line " + std::to_string(atoms_line_) + ")");
    }

    // The grain of atom `tok` on `line`; records the line and rejects a repeat.
    size_t grain_of(int64_t line, std::string_view tok, std::vector<int64_t>& seen, const char* section) {
        const int64_t id = integer(line, tok, "atom id");
        if (id < 1 || id > *atoms_)
            fail(line, "atom id " + std::to_string(id) + ": expected 1.." + std::to_string(*atoms_) + " (the header's '" +
                           std::to_string(*atoms_) + " atoms')");
        const size_t k = static_cast<size_t>(id - 1);
        if (seen[k] != 0)
            fail(line, "atom id " + std::to_string(id) + " appears twice in the " + section + " section (first on line " +
                           std::to_string(seen[k]) + "): expected each id 1.." + std::to_string(*atoms_) + " once");
        seen[k] = line;
        return k;
    }

    void one_more(int64_t line, const char* section) {
        if (count_ == *atoms_)
            fail(line, std::string("a line beyond the ") + std::to_string(*atoms_) + " of the " + section +
                           " section: expected a section keyword or the end of the file ('" + std::to_string(*atoms_) +
                           " atoms' on line " + std::to_string(atoms_line_) + ")");
        ++count_;
    }

    void atom(int64_t line, const std::vector<std::string_view>& t) {
        one_more(line, "Atoms");
        if (t.size() != 7 && t.size() != 10)
            fail(line, "atom line '" + join(t) + "' has " + std::to_string(t.size()) +
                           " columns: expected 7 (atom-ID atom-type diameter density x y z) or 10 (with image flags)");
        const size_t k = grain_of(line, t[0], atom_line_, "Atoms");
        const int64_t type = integer(line, t[1], "atom type");
        if (type < 1 || type > *types_)
            fail(line, "atom type " + std::to_string(type) + ": expected 1.." + std::to_string(*types_));
        const double diameter = number(line, t[2], "diameter"), density = number(line, t[3], "density");
        if (!(diameter > 0.0 && std::isfinite(diameter)))
            fail(line, "diameter " + std::string(t[2]) + " of atom " + std::string(t[0]) + ": expected a finite number > 0");
        if (!(density > 0.0 && std::isfinite(density))) fail(line, "density '" + std::string(t[3]) + "': expected > 0");
        diameter_[k] = diameter;
        density_[k] = density;
        const double x = number(line, t[4], "x"), y = number(line, t[5], "y"), z = number(line, t[6], "z");
        for (size_t c = 7; c < t.size(); ++c) integer(line, t[c], "image flag");
        if (z != 0.0) fail(line, "z = " + std::string(t[6]) + " of atom " + std::string(t[0]) + ": expected 0 (a 2D file, the disks in the x-y plane)");
        auto inside = [&](double v, const double* b, const char* axis, std::string_view tok) {
            if (!(v >= b[0] && v < b[1]))
                fail(line, std::string(axis) + " = " + std::string(tok) + " of atom " + std::string(t[0]) +
                               ": expected inside the file's box, " + format_value(b[0]) + " <= " + axis + " < " +
                               format_value(b[1]) + " (read_data would not place it)");
        };
        inside(x, xbox_, "x", t[4]);
        inside(y, ybox_, "y", t[5]);
        GrainState& g = config_.grains[k];
        g.x = x;
        g.z = y;  // LAMMPS y is our vertical z
    }

    void velocity(int64_t line, const std::vector<std::string_view>& t) {
        one_more(line, "Velocities");
        if (t.size() != 7)
            fail(line, "velocity line '" + join(t) + "' has " + std::to_string(t.size()) +
                           " columns: expected 7 (atom-ID vx vy vz wx wy wz, atom_style sphere)");
        const size_t k = grain_of(line, t[0], velocity_line_, "Velocities");
        const double vx = number(line, t[1], "vx"), vy = number(line, t[2], "vy");
        const char* names[] = {"vz", "wx", "wy"};
        for (int c = 0; c < 3; ++c)
            if (number(line, t[3 + c], names[c]) != 0.0)
                fail(line, std::string(names[c]) + " = " + std::string(t[3 + c]) + " of atom " + std::string(t[0]) +
                               ": expected 0 (a 2D file: motion in the x-y plane, rotation about z)");
        GrainState& g = config_.grains[k];
        g.vx = vx;
        g.vz = vy;
        g.omega = number(line, t[6], "wz");  // counter-clockwise in x-y is counter-clockwise in our x-z
    }

    std::string path_;
    const PileDef& pile_;
    Configuration config_;
    Section section_ = Section::Header;
    std::optional<int64_t> atoms_, types_;
    int64_t atoms_line_ = 0, atoms_begin_ = 0, velocities_begin_ = 0, count_ = 0;
    bool atoms_seen_ = false, velocities_seen_ = false;
    double xbox_[2] = {-0.5, 0.5}, ybox_[2] = {-0.5, 0.5}, zbox_[2] = {-0.5, 0.5};  // read_data's defaults
    std::vector<int64_t> atom_line_, velocity_line_;  // line of each atom's entry, 0 = none yet
    std::vector<double> diameter_, density_;          // each atom's, as read
};

}  // namespace

std::string lammps_data_text(const Configuration& c, const std::string& origin) {
    if (c.grains.empty()) throw InvalidParameter("configuration grains", "0", "at least one grain to write");
    validate_sizes(c);
    const bool sized = !c.diameters.empty();
    const double d = c.grain_diameter, L = c.box_width;
    double x_lo = 0.0, x_hi = L, y_lo = c.box_z, top = c.box_z;
    for (size_t i = 0; i < c.grains.size(); ++i) {
        const GrainState& g = c.grains[i];
        for (const auto& [v, name] : {std::pair{g.x, "x"}, {g.z, "z"}, {g.vx, "vx"}, {g.vz, "vz"}, {g.omega, "omega"}})
            require_finite("grain " + std::to_string(i) + "." + name, v);
        const double R = radius_of(c, i);
        x_lo = std::min(x_lo, g.x - R);
        x_hi = std::max(x_hi, g.x + R);
        y_lo = std::min(y_lo, g.z - R);
        top = std::max(top, g.z + R);
    }
    const size_t n = c.grains.size();
    std::ostringstream os;
    os << "# arches configuration: N=" << n << " L=" << g17(L) << " floor_y=" << g17(c.box_z) << " d=" << g17(d)
       << " m=" << g17(c.grain_mass) << '\n'
       << "# from: " << (origin.empty() ? std::string("(not given)") : one_line(origin)) << '\n'
       << "# arches x = LAMMPS x, arches z (vertical) = LAMMPS y, LAMMPS z = 0 (dimension 2, atom_style sphere, units lj);\n"
       << "# side walls x = 0 and x = " << g17(L) << ", floor y = " << g17(c.box_z)
       << ", not in this file: fix wall/gran ... xplane 0.0 " << g17(L) << " / yplane " << g17(c.box_z) << " NULL;\n"
       << (sized ? "# sizes: every atom its own diameter and mass (the density gives it with 4/3 pi r^3); d and m "
                   "above are the mean diameter's; not stored: orientation, contacts, tangential history\n\n"
                 : "# mass: set type 1 mass " + g17(c.grain_mass) +
                       " (the density gives it with 4/3 pi r^3); not stored: orientation, contacts, tangential history\n\n")
       << n << " atoms\n1 atom types\n\n"
       << g17(x_lo - d) << ' ' << g17(x_hi + d) << " xlo xhi\n"
       << g17(y_lo - d) << ' ' << g17(top + 10.0 * d) << " ylo yhi\n"
       << "-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n";
    // The density read_data turns into the grain's mass: m = density 4/3 pi r^3.
    auto density_of = [](double diameter, double mass) { return 6.0 * mass / (M_PI * diameter * diameter * diameter); };
    const std::string diameter = g17(d), density = g17(density_of(d, c.grain_mass));
    for (size_t i = 0; i < n; ++i) {
        const GrainState& g = c.grains[i];
        if (sized)
            os << i + 1 << " 1 " << g17(c.diameters[i]) << ' ' << g17(density_of(c.diameters[i], c.masses[i])) << ' '
               << g17(g.x) << ' ' << g17(g.z) << " 0\n";
        else
            os << i + 1 << " 1 " << diameter << ' ' << density << ' ' << g17(g.x) << ' ' << g17(g.z) << " 0\n";
    }
    os << "\nVelocities\n\n";
    for (size_t i = 0; i < n; ++i) {
        const GrainState& g = c.grains[i];
        os << i + 1 << ' ' << g17(g.vx) << ' ' << g17(g.vz) << " 0 0 0 " << g17(g.omega) << '\n';
    }
    return os.str();
}

void write_lammps_data(const std::string& path, const Configuration& c, const std::string& origin) {
    const std::string text = lammps_data_text(c, origin);
    std::error_code ec;
    if (std::filesystem::exists(path, ec))
        throw std::runtime_error(path + ": already exists: refusing to overwrite it (remove it or choose another name)");
    write_file_atomically(path, text);
}

Configuration read_lammps_data(const std::string& path, const PileDef& pile, double floor_y) {
    require_finite("floor_y", floor_y);
    return DataFileReader(path, pile, floor_y).read();
}

}  // namespace arches
