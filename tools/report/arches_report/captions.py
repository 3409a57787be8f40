"""The figure captions: what each figure shows, with this run's analysis
parameters (slab, phi slab, tail threshold, bond-order cutoffs) read from
analysis.json "parameters", not assumed."""
from .run_data import slab_text


def _param(runs, *keys, default=None):
    for r in runs:
        v = r.parameter(*keys)
        if v is not None:
            return v
    return default


def captions(runs):
    slab = slab_text(runs) + " (the paper: 35 ± 5 d)"
    phi_slab = _param(runs, "phi_slab_fraction", default=0.5)
    tail = _param(runs, "tail", "threshold", default=1.0)
    cutoff = _param(runs, "bond_order", "neighbour_cutoff", default=1.2)
    crystal = _param(runs, "bond_order", "crystalline_threshold", default=0.7)
    return {
        "fig1_snapshots": "Fig. 1 — static piles at the lowest Γ, at Γ_min and at the highest Γ (one tap of the "
                          "first replica); disks coloured by the trace of their stress tensor (mg/d), arches drawn "
                          "as segments joining the centres of grains linked by mutually stabilizing contacts.",
        "fig1_snapshots_psi6": "Fig. 1, coloured by order — the same piles, each disk coloured by its bond order "
                               "|ψ6| (neighbours closer than %g d; 1 in a hexagonal crystal, grains above %g count "
                               "as crystalline). Beside the Tr σ colouring it shows whether arches and stress "
                               "follow the crystalline patches." % (cutoff, crystal),
        "fig2_phi_arches": "Fig. 2 — (a) mean packing fraction φ (slab of %g %% of the column height centred on the "
                           "centre of mass), (b) fraction of grains in arches, (c) arch size distribution n(s) "
                           "(s = 1: grains in no arch) at the Γ nearest 2.19. Error bars: sem over the replicas. "
                           "Dotted lines: Γ_min ± σ." % (100 * phi_slab),
        "fig3_normal_force": "Fig. 3 — (a) mean normal force of grain–grain contacts against depth below the free "
                             "surface, (b) PDF of F_n/⟨F_n⟩ in the %s, semi-log, with the fitted tails above "
                             "x = %g; inset: F_n below the mean on linear axes." % (slab, tail),
        "fig4_msc_forces": "Fig. 4 — mean normal (a) and tangential (b) contact force of mutually stabilizing "
                           "contacts (MSC, blue) and the others (red), %s." % slab,
        "fn_pdfs_by_species": "F_n PDFs of a polydisperse pile by the species of the two grains of each contact "
                              "(small: below the mean diameter), at Γ_min, each in units of its own mean "
                              "(fn_pdfs_by_species.csv).",
        "fig5_force_pdfs": "Fig. 5 — PDFs of F_n (a) and |F_t| (b), MSC (blue) and non-MSC (red) at Γ_min, each "
                           "normalised by its own mean; lines: fitted tails exp(−c x^α) above x = %g with the "
                           "bootstrap interval of α; %s." % (tail, slab),
        "fig6_stress_means": "Fig. 6 — mean trace (a) and deviator Dev σ = σ_zz − σ_xx (b) of the grain stress "
                             "for in-arch (blue) and out-of-arch (red) grains, %s." % slab,
        "fig7_stress_pdfs": "Fig. 7 — PDFs of Tr σ (a) and Dev σ (b) for in-arch (blue) and out-of-arch (red) "
                            "grains at Γ_min, in units of the slab's mean Tr σ; %s." % slab,
        "phi_psi6": "φ against ψ6 (the mean |ψ6| of the grains in the φ slab) over every recorded tap of every "
                    "replica, one colour per Γ, lines joining a replica's successive taps (tap_series.csv). "
                    "Replicas of one Γ that sit apart, or a chain that keeps moving towards higher φ and ψ6 "
                    "(crystallising), are what the between-replica error and R̂ measure: such a point is not "
                    "steady, and its mean is the mean of chains at different levels.",
        "wall_loads": "Wall loads against tap number, every replica of every Γ (tap_series.csv; mg): (a) the "
                      "floor's normal load with the pile's weight N m g dotted, (b) the side walls' normal loads "
                      "(compressive positive; solid left, dashed right), (c) their shear loads along +z, negative "
                      "when a wall's friction holds grains up. At rest floor normal − left shear − right shear = "
                      "N m g: a floor load below the weight line is weight carried by the walls (Janssen), and a "
                      "drift with the taps is the side-wall stress the taps lock in.",
    }
