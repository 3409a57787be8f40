"""Every quantitative statement of the paper, as data: which number of
analysis.json it is judged on, at which points, against which range, by which
rule. evaluation.py runs the table (readers.py and derived.py read the numbers,
verdicts.py applies the rules); nothing here computes.

A verdict is "reproduced", "not reproduced" or "not resolved" (verdicts.py
and docs/reproduction.md, "How the report judges the paper's claims"). The
ranges are our reading of the paper's words ("roughly 50 %" -> 35-65 %, "about
20 %" -> 10-30 %, "similar" -> within ±10 %); `reading` says why."""
from collections import namedtuple

from .units import COUNT, EXPONENT, FRACTION, PERCENT, RATIO

# Where a claim is read.
GAMMA_MIN = "Γ_min"                   # the point nearest Γ_min (RunData.point_at_gamma_min)
LOWEST = "lowest Γ"                   # the paper's 2.19: this run's lowest Γ
LOWEST_VS_GAMMA_MIN = "lowest Γ vs Γ_min"
SWEEP = "all points together"         # a shape of the curve over Γ: every point must be usable
EVERY = "every steady point"          # "always", "in all packings": the usable points, others left out
FIG3 = "the Γ of Fig. 3"              # lowest, Γ_min and highest, as Fig. 3 shows them: the usable ones

# key: a short name (tests, report.json); figure, statement: the paper's; quantity: what the number is;
# reads: where in analysis.json (or the CSVs next to it); at: where it is read (above); range: (lo, hi),
# None for an open end; rule: verdicts.RULES; reader: (name in readers/derived READERS, *arguments);
# unit: units.py; reading: why the range is what it is.
Spec = namedtuple("Spec", "key figure statement quantity reads at range rule reader unit reading")

# Tail exponents: "exponential" is alpha in [0.8, 1.2] (the paper judged by eye on
# a semi-log plot; a 20 % change of the exponent is what bends the line visibly
# over the decade of the tail); "faster than exponential" lies above that band.
EXPONENTIAL = (0.8, 1.2)
FASTER = (1.2, None)
ALPHA_QUANTITY = "α of the stretched-exponential tail fit exp(−c x^α) of x = F/⟨F⟩ above the tail threshold"

SPECS = [
    Spec("phi_minimum", "Fig. 2a", "φ(Γ) has a minimum at intermediate Γ",
         "fraction of the bootstrap replicates (over replicas) in which φ(Γ) has an interior minimum",
         "gamma_min.interior_fraction", SWEEP, (0.95, None), "bootstrap_fraction",
         ("interior_fraction",), PERCENT,
         "a minimum found in ≥ 95 % of the resamplings of the replicas, rejected at ≤ 5 %"),
    Spec("gamma_min_paper", "Fig. 3", "Γ_min = 4.93 for N = 512 (6.59 for N = 2048)",
         "Γ_min / the paper's Γ_min (parabola in ln Γ; 95 % interval ±1.96 × its bootstrap uncertainty)",
         "gamma_min.value, .uncertainty, .method", SWEEP, (0.85, 1.15), "interval",
         ("gamma_min_ratio",), RATIO,
         "±15 %: half the step between the paper's neighbouring Γ = 4.93 and 6.59, its grid's resolution"),
    Spec("inarch_maximum", "Fig. 2b", "the fraction of in-arch grains has its maximum near Γ_min",
         "in-arch fraction per point: its maximum against both ends of the Γ range",
         "points[].in_arch_fraction", SWEEP, None, "interior_maximum", ("inarch_maximum",), FRACTION,
         "the maximum at the point nearest Γ_min or a neighbour, above both ends beyond the 95 % intervals"),
    Spec("largest_arch", "Fig. 2c", "no arch of more than 10 grains",
         "largest arch over all taps and replicas", "points[].largest_arch", EVERY, (None, 10),
         "max_at_most", ("largest_arch",), COUNT, "the paper's words"),
    Spec("fabric_bound", "§5", "deviatoric fabric < 5 % of the fabric trace in all packings",
         "(λ1 − λ2)/Tr F of the grain–grain contacts, largest over all taps and replicas (the per-packing "
         "maximum), beside the noise floor √(π/(4 N_c))",
         "points[].fabric_deviator_fraction.max, fabric_noise_floor", EVERY, (None, 0.05), "max_below",
         ("packing_max", "fabric_deviator_fraction", "fabric_noise_floor", True), PERCENT,
         "“all our packings”: the largest value of any packing; the frame-free deviator of the grains' own "
         "contacts — the other readings are in the bounds table"),
    Spec("sxz_bound", "§4", "σ_xz < 1 % of Tr σ in all packings",
         "|Σ σ_xz / Σ Tr σ| over the whole pile, largest over all taps and replicas",
         "points[].sxz_over_trace_pile.min/.max", EVERY, (None, 0.01), "max_below",
         ("packing_max", "sxz_over_trace_pile", None, False), PERCENT,
         "“all our packings”; the paper speaks of the principal directions of the packing's stress, so the "
         "whole pile — the slab's value is in the bounds table"),
    Spec("depth_linear", "Fig. 3a", "⟨F_n⟩ increases roughly linearly with depth",
         "R² of a straight line through the 1 d bins of ⟨F_n⟩(depth), top and bottom 2 d left out",
         "fig3a_fn_vs_depth.csv (fn_mean, fn_sem)", FIG3, (0.95, None), "every_line", ("each", "depth_line"),
         FRACTION, "R² ≥ 0.95 with a positive slope at each Γ Fig. 3a shows (lowest, Γ_min, highest); curved only "
         "if R² < 0.9 and the residuals exceed 2 bin errors"),
    Spec("depth_lowest_smaller", "Fig. 3a", "for the lowest Γ, ⟨F_n⟩ is smaller at all depths",
         "⟨F_n⟩(depth) at the lowest Γ minus at Γ_min, per 1 d bin (top and bottom 2 d left out)",
         "fig3a_fn_vs_depth.csv (fn_mean, fn_sem)", LOWEST_VS_GAMMA_MIN, (None, 0), "every_bin_below",
         ("depth_difference",), FRACTION,
         "smaller in every bin, beyond the 95 % interval in at least half; contradicted by one bin "
         "larger beyond it"),
    # Figs. 4 and 6 plot the means against Γ, and the text says what holds over the sweep
    # ("the general trends are quite similar. It is clear that MSC [...] have, in average,
    # larger (roughly 50 %) normal and tangential forces"; "In-arch grains support, in
    # average, [...] about 20 % higher"): read at every steady point, each within the range.
    Spec("msc_fn_excess", "Fig. 4a", "MSC mean F_n ≈ 50 % larger than non-MSC",
         "⟨F_n⟩_MSC / ⟨F_n⟩_non-MSC − 1, at each point", "slab_means.msc_fn, .non_msc_fn", EVERY, (0.35, 0.65),
         "every_interval", ("relative_every", "msc_fn", "non_msc_fn", "non_msc_fn"), PERCENT,
         "“roughly 50 %”, over the Γ of Fig. 4"),
    Spec("msc_ft_excess", "Fig. 4b", "MSC mean F_t ≈ 50 % larger than non-MSC",
         "⟨|F_t|⟩_MSC / ⟨|F_t|⟩_non-MSC − 1, at each point", "slab_means.msc_ft, .non_msc_ft", EVERY, (0.35, 0.65),
         "every_interval", ("relative_every", "msc_ft", "non_msc_ft", "non_msc_ft"), PERCENT,
         "“roughly 50 %”, over the Γ of Fig. 4"),
    Spec("trace_excess", "Fig. 6a", "in-arch Tr σ ≈ 20 % larger than out-of-arch",
         "⟨Tr σ⟩_in / ⟨Tr σ⟩_out − 1, at each point", "slab_means.in_arch_trace, .out_arch_trace", EVERY,
         (0.10, 0.30), "every_interval", ("relative_every", "in_arch_trace", "out_arch_trace", "out_arch_trace"),
         PERCENT, "“about 20 %”, over the Γ of Fig. 6"),
    Spec("dev_similar", "Fig. 6b", "in-arch and out-of-arch Dev σ similar",
         "(⟨Dev σ⟩_in − ⟨Dev σ⟩_out) / ⟨Tr σ⟩_out, at each point",
         "slab_means.in_arch_dev, .out_arch_dev, .out_arch_trace",
         EVERY, (-0.10, 0.10), "every_interval",
         ("relative_every", "in_arch_dev", "out_arch_dev", "out_arch_trace"),
         PERCENT, "within ±10 % of the trace, half the trace's own difference, over the Γ of Fig. 6; Dev can "
         "be near 0, so a ratio of deviators means nothing"),
    Spec("trace_pdf_peak", "Fig. 7a", "in-arch Tr σ PDF has a clear maximum around the mean",
         "peak / dip of the 3-bin running sum of the in-arch Tr σ counts (peak in [0.5, 1.5] ⟨Tr σ⟩, dip "
         "between 0.1 ⟨Tr σ⟩ and the peak)", "fig7_stress_pdfs.csv (count)", GAMMA_MIN, (1.25, None),
         "interval", ("pdf_peak", "in_arch_trace"), RATIO, "“clear”: the peak 25 % above the dip"),
    Spec("dev_positive", "Fig. 7b", "the mean deviator Dev σ is always positive",
         "⟨Dev σ⟩ of in-arch and of out-of-arch grains, at every point", "slab_means.in_arch_dev, .out_arch_dev",
         EVERY, (0.0, None), "every_interval", ("summaries", "in_arch_dev", "out_arch_dev"), FRACTION,
         "“always”: every population at every point"),
    Spec("nonmsc_fn_exponential", "Fig. 5a", "non-MSC F_n: exponential tail at Γ_min", ALPHA_QUANTITY,
         "tail_fits.non_msc_fn", GAMMA_MIN, EXPONENTIAL, "interval", ("alpha", "non_msc_fn"), EXPONENT,
         "exponential: α within 20 % of 1"),
    Spec("msc_fn_faster", "Fig. 5a", "MSC F_n: faster than exponential tail at Γ_min", ALPHA_QUANTITY,
         "tail_fits.msc_fn", GAMMA_MIN, FASTER, "interval", ("alpha", "msc_fn"), EXPONENT,
         "above the exponential band"),
    Spec("msc_ft_faster", "Fig. 5b", "MSC F_t: somewhat faster than exponential tail at Γ_min", ALPHA_QUANTITY,
         "tail_fits.msc_ft", GAMMA_MIN, FASTER, "interval", ("alpha", "msc_ft"), EXPONENT,
         "above the exponential band"),
    Spec("all_fn_faster", "Fig. 3b", "all F_n: faster than exponential tail at stronger taps (Γ_min)",
         ALPHA_QUANTITY, "tail_fits.all_fn", GAMMA_MIN, FASTER, "interval", ("alpha", "all_fn"), EXPONENT,
         "above the exponential band"),
    Spec("low_all_fn_exponential", "Fig. 3b", "at Γ = 2.19 (lowest Γ): exponential tail of all F_n",
         ALPHA_QUANTITY, "tail_fits.all_fn", LOWEST, EXPONENTIAL, "interval", ("alpha", "all_fn"), EXPONENT,
         "exponential: α within 20 % of 1"),
    Spec("low_msc_fn_exponential", "§6", "at Γ = 2.19: the MSC F_n tail is exponential", ALPHA_QUANTITY,
         "tail_fits.msc_fn", LOWEST, EXPONENTIAL, "interval", ("alpha", "msc_fn"), EXPONENT,
         "exponential: α within 20 % of 1"),
    Spec("low_nonmsc_fn_exponential", "§6", "at Γ = 2.19: the non-MSC F_n tail is exponential", ALPHA_QUANTITY,
         "tail_fits.non_msc_fn", LOWEST, EXPONENTIAL, "interval", ("alpha", "non_msc_fn"), EXPONENT,
         "exponential: α within 20 % of 1"),
    Spec("low_fewer_large_arches", "§6", "at Γ = 2.19: fewer arches of ≥ 3 grains than at Γ_min",
         "arches of s ≥ 3 per grain per tap, lowest Γ / Γ_min − 1", "arch_count_by_size, taps, grains",
         LOWEST_VS_GAMMA_MIN, (None, 0.0), "interval", ("arches_3plus",), PERCENT, "“fewer”: below 0"),
    Spec("low_msc_similar", "§6", "at Γ = 2.19: a similar number of MSC as at stronger taps",
         "MSC fraction of the grain contacts, lowest Γ / Γ_min − 1", "msc_fraction", LOWEST_VS_GAMMA_MIN,
         (-0.10, 0.10), "interval", ("relative_between", "msc_fraction"), PERCENT, "“similar”: within ±10 %"),
]

# "In all packings": the other readings of the two bounds, shown beside the
# paper's (SPECS fabric_bound, sxz_bound) in the report's bounds table.
PAPER_BOUNDS = ("fabric_bound", "sxz_bound")
BOUND_SPECS = [
    Spec("fabric_walls_bound", "§5", "deviatoric fabric < 5 % (with wall contacts)",
         "(λ1 − λ2)/Tr F, grain–grain and grain–wall contacts, per-packing maximum",
         "points[].fabric_deviator_fraction_walls.max, fabric_noise_floor_walls", EVERY, (None, 0.05), "max_below",
         ("packing_max", "fabric_deviator_fraction_walls", "fabric_noise_floor_walls", True), PERCENT,
         "walls included: their normals are horizontal or vertical by construction"),
    Spec("fabric_excess_bound", "§5", "|F_zz − F_xx|/Tr F < 5 %",
         "|F_zz − F_xx|/Tr F, grain–grain contacts, per-packing maximum",
         "points[].fabric_vertical_excess.min/.max", EVERY, (None, 0.05), "max_below",
         ("packing_max", "fabric_vertical_excess", "fabric_noise_floor", False), PERCENT,
         "signed and unbiased by noise, but blind to F_xz"),
    Spec("fabric_excess_walls_bound", "§5", "|F_zz − F_xx|/Tr F < 5 % (with wall contacts)",
         "|F_zz − F_xx|/Tr F, grain–grain and grain–wall contacts, per-packing maximum",
         "points[].fabric_vertical_excess_walls.min/.max", EVERY, (None, 0.05), "max_below",
         ("packing_max", "fabric_vertical_excess_walls", "fabric_noise_floor_walls", False), PERCENT,
         "signed, walls included"),
    Spec("sxz_slab_bound", "§4", "σ_xz < 1 % of Tr σ (slab)",
         "|Σ σ_xz / Σ Tr σ| over the slab's grains, per-packing maximum", "points[].sxz_over_trace.min/.max",
         EVERY, (None, 0.01), "max_below", ("packing_max", "sxz_over_trace", None, False), PERCENT,
         "the slab of Figs. 3b-7 (its depth and width: analysis.json parameters)"),
]
