// LAMMPS data files of a static configuration (atom_style sphere, dimension 2):
// writing any Configuration as one, and reading one back as the start of a run.
// Used to start arches and LAMMPS from the same configuration (the inputs in
// bench/lammps and /work/shared/peers/lammps read such files with read_data).
//
// Units and axes: reduced units d, m, g throughout (LAMMPS `units lj` with
// d = m = g = 1). The 2D plane is LAMMPS' x-y: our horizontal x is LAMMPS x, our
// vertical z is LAMMPS y, and LAMMPS z (out of the plane) is 0. Our side walls
// are at LAMMPS x = 0 and x = L, our floor z = box_z at LAMMPS y = box_z (0 for
// every static configuration: the box is at rest between taps). The walls are
// not in the file: LAMMPS inputs add them with `fix wall/gran ... xplane 0.0 L`
// and `yplane 0.0 NULL`. Our counter-clockwise omega is LAMMPS' wz.
//
// Format written (read_data's, https://docs.lammps.org/read_data.html):
//   # arches configuration: N=.. L=.. floor_y=.. d=.. (the title line) + comment lines
//   N atoms / 1 atom types
//   -d L+d xlo xhi                the walls at 0 and L, one diameter inside the box
//   box_z-d top+10d ylo yhi       the floor inside; 10 d of room above the top grain
//   -0.5 0.5 zlo zhi              (a free flight from the box's peak speed Gamma/pi^2
//                                  climbs Gamma^2/(2 pi^4) d: 10 d at Gamma = 44)
//   Atoms # sphere:     atom-ID atom-type diameter density x y z    (ID = grain index + 1)
//   Velocities:         atom-ID vx vy vz wx wy wz
// Doubles are written with 17 significant digits and read back correctly
// rounded, so a round trip gives the same bits. The density is 6 m / (pi d^3):
// LAMMPS 29 Sep 2021 gives a sphere-style atom the mass 4/3 pi r^3 density even
// in 2D, so the file alone gives each disk the mass m; the model's inputs set it
// anyway (`set type 1 mass 1.0`). A polydisperse configuration gets each atom's
// own diameter and the density 6 m_i / (pi d_i^3) of its own mass. The reader
// uses the density only when the diameters are not all the pile's: then every
// grain has its diameter and the mass density pi d_i^3 / 6, as read_data would.
//
// What a data file does not hold: the orientation theta (atom_style sphere has
// none; it is read as 0), the contacts and their history (tangential springs
// zeta, formation order: see place_configuration() in arches/scene.h), the step
// and time (read as 0).
//
// Reading accepts what read_data accepts for such a file: the title line, then
// header lines ("N atoms", "N atom types", the three box lines; other counts
// only if 0; a tilt line only if 0 0 0), then sections. Comments (# to the end
// of a line) and blank lines are skipped anywhere. "Atoms" may carry the
// "# sphere" comment (another style is an error); its lines have 7 columns, or
// 10 with image flags. "Velocities" is optional (missing: grains at rest); other
// sections (Masses, Pair Coeffs, ...) are skipped. Atom ids must be exactly
// 1..N, in any order: atom id k becomes grain k - 1, so grain indices are the
// dump's and LAMMPS' ids minus one both ways. Every error is one line naming the
// file, the line number, what was found and what was expected.
#pragma once

#include <string>

#include "arches/configuration.h"
#include "arches/pile.h"

namespace arches {

/// The text of a LAMMPS data file of `c`'s grains (positions, velocities, omega;
/// contacts are not written). `origin` says where the configuration came from;
/// it goes into the comment header with N, L, the floor and d (one line: newlines
/// become spaces).
std::string lammps_data_text(const Configuration& c, const std::string& origin);

/// Writes lammps_data_text(c, origin) to `path` atomically (temporary file +
/// rename, arches/checkpoint.h). Refuses to overwrite: throws std::runtime_error
/// naming `path` if it exists.
void write_lammps_data(const std::string& path, const Configuration& c, const std::string& origin);

/// Reads a LAMMPS data file written by lammps_data_text(), by gen_data.py or by
/// LAMMPS' write_data for such a pile, as a Configuration of `pile`: box_width,
/// grain_diameter and grain_mass are the pile's (the file has no walls and no
/// mass), box_z = floor_y (the LAMMPS y of the floor: 0 in the model's inputs),
/// step = 0, time = 0, theta = 0, no contacts. If every atom's diameter is the
/// pile's grain diameter (within 1e-12 relative) the grains are monosized, with
/// the pile's mass; otherwise the configuration carries per-grain diameters and
/// masses (from the densities, above).
/// Throws std::runtime_error "PATH: line L: ..." on a missing or truncated file,
/// a malformed line, a diameter or density not > 0, a duplicate or out-of-range id, or an atom
/// outside the file's own box (read_data would drop it). Does not check the
/// configuration against the pile's box: validate_start_configuration() does.
Configuration read_lammps_data(const std::string& path, const PileDef& pile, double floor_y = 0.0);

}  // namespace arches
