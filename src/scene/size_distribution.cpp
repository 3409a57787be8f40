// Grain-size distributions (arches/size_distribution.h).
#include "arches/size_distribution.h"

#include <algorithm>
#include <cmath>

#include "arches/errors.h"
#include "arches/normal_distribution.h"

namespace arches {

namespace {

// Lognormal with median 1 truncated at +-cut sigma: E[D^k] up to the common
// factor 1 / (Phi(cut) - Phi(-cut)), i.e. exp(k^2 s^2 / 2) (Phi(cut - k s) - Phi(-cut - k s)).
double lognormal_moment(double sigma, double cut, int k) {
    const double ks = k * sigma;
    return std::exp(0.5 * ks * ks) * (normal_cdf(cut - ks) - normal_cdf(-cut - ks));
}

// A diameter before any scaling, from one uniform u in [0, 1): bidisperse 1 or
// ratio, uniform in [min, max], lognormal of median 1 (truncated at +-cut sigma).
// The arithmetic of draw_diameters' draws, whose bits it keeps.
double raw_diameter(const SizeDistributionDef& def, double u) {
    switch (def.kind) {
        case SizeDistributionKind::Monodisperse: return 1.0;
        case SizeDistributionKind::Bidisperse: return u < def.fraction ? def.ratio : 1.0;
        case SizeDistributionKind::Uniform: return def.min + (def.max - def.min) * u;
        case SizeDistributionKind::Lognormal: {
            const double lo = normal_cdf(-def.cut), hi = normal_cdf(def.cut);
            return std::exp(def.sigma * normal_quantile(lo + (hi - lo) * u));
        }
    }
    return 1.0;
}

// The expectation of raw_diameter over u.
double raw_mean(const SizeDistributionDef& def) {
    switch (def.kind) {
        case SizeDistributionKind::Monodisperse: return 1.0;
        case SizeDistributionKind::Bidisperse: return 1.0 + def.fraction * (def.ratio - 1.0);
        case SizeDistributionKind::Uniform: return 0.5 * (def.min + def.max);
        case SizeDistributionKind::Lognormal:
            return lognormal_moment(def.sigma, def.cut, 1) / (normal_cdf(def.cut) - normal_cdf(-def.cut));
    }
    return 1.0;
}

}  // namespace

double relative_diameter(const SizeDistributionDef& def, double u) {
    validate(def);
    if (!(u >= 0.0 && u < 1.0)) throw InvalidParameter("uniform draw", format_value(u), "0 <= u < 1");
    return raw_diameter(def, u) / raw_mean(def);
}

const char* size_distribution_name(SizeDistributionKind kind) {
    switch (kind) {
        case SizeDistributionKind::Monodisperse: return "monodisperse";
        case SizeDistributionKind::Bidisperse: return "bidisperse";
        case SizeDistributionKind::Uniform: return "uniform";
        case SizeDistributionKind::Lognormal: return "lognormal";
    }
    return "unknown";
}

void validate(const SizeDistributionDef& def) {
    switch (def.kind) {
        case SizeDistributionKind::Monodisperse: return;
        case SizeDistributionKind::Bidisperse:
            if (!(def.ratio > 1.0 && std::isfinite(def.ratio)))
                throw InvalidParameter("size_distribution.ratio", format_value(def.ratio),
                                       "a finite number > 1 (large / small diameter)");
            if (!(def.fraction >= 0.0 && def.fraction <= 1.0))
                throw InvalidParameter("size_distribution.fraction", format_value(def.fraction), "0 <= fraction <= 1");
            return;
        case SizeDistributionKind::Uniform:
            if (!(def.min > 0.0 && std::isfinite(def.min)))
                throw InvalidParameter("size_distribution.min", format_value(def.min), "a finite number > 0 [d]");
            if (!(def.max >= def.min && std::isfinite(def.max)))
                throw InvalidParameter("size_distribution.max", format_value(def.max),
                                       ">= size_distribution.min = " + format_value(def.min) + " [d]");
            return;
        case SizeDistributionKind::Lognormal:
            if (!(def.sigma >= 0.0 && def.sigma <= 2.0))
                throw InvalidParameter("size_distribution.sigma", format_value(def.sigma), "0 <= sigma <= 2");
            if (!(def.cut > 0.0 && def.cut <= 10.0))
                throw InvalidParameter("size_distribution.cut", format_value(def.cut), "0 < cut <= 10 [sigma]");
            return;
    }
    throw InvalidParameter("size_distribution.kind", std::to_string(static_cast<int>(def.kind)),
                           "monodisperse, bidisperse, uniform or lognormal");
}

std::vector<double> draw_diameters(const SizeDistributionDef& def, int32_t count, double mean_diameter, Rng& rng) {
    validate(def);
    if (count < 0) throw InvalidParameter("grain count", std::to_string(count), ">= 0");
    if (!(mean_diameter > 0.0 && std::isfinite(mean_diameter)))
        throw InvalidParameter("mean diameter", format_value(mean_diameter), "a finite number > 0 [d]");
    std::vector<double> d(static_cast<size_t>(count), 1.0);
    if (def.kind != SizeDistributionKind::Monodisperse)  // one uniform a grain (none for one size)
        for (double& x : d) x = raw_diameter(def, rng.uniform());
    double sum = 0.0;
    for (double x : d) sum += x;
    const double scale = count > 0 ? mean_diameter * count / sum : 1.0;
    for (double& x : d) x *= scale;
    return d;
}

double size_distribution_cv(const SizeDistributionDef& def) {
    validate(def);
    switch (def.kind) {
        case SizeDistributionKind::Monodisperse: return 0.0;
        case SizeDistributionKind::Bidisperse: {
            const double f = def.fraction;
            return (def.ratio - 1.0) * std::sqrt(f * (1.0 - f)) / raw_mean(def);
        }
        case SizeDistributionKind::Uniform: return (def.max - def.min) / std::sqrt(12.0) / raw_mean(def);
        case SizeDistributionKind::Lognormal: {
            const double z = normal_cdf(def.cut) - normal_cdf(-def.cut);
            const double m1 = raw_mean(def), m2 = lognormal_moment(def.sigma, def.cut, 2) / z;
            return std::sqrt(std::max(0.0, m2 / (m1 * m1) - 1.0));
        }
    }
    return 0.0;
}

double smallest_relative_diameter(const SizeDistributionDef& def) {
    validate(def);
    switch (def.kind) {
        case SizeDistributionKind::Monodisperse: return 1.0;
        case SizeDistributionKind::Bidisperse: return def.fraction >= 1.0 ? 1.0 : 1.0 / raw_mean(def);
        case SizeDistributionKind::Uniform: return def.min / raw_mean(def);
        case SizeDistributionKind::Lognormal: return std::exp(-def.cut * def.sigma) / raw_mean(def);
    }
    return 1.0;
}

const char* mass_rule_name(MassRule rule) { return rule == MassRule::Area ? "area" : "constant"; }

std::vector<double> grain_masses(const std::vector<double>& diameters, double mean_diameter, double mass,
                                 MassRule rule) {
    std::vector<double> m;
    m.reserve(diameters.size());
    for (const double d : diameters) {
        const double relative = d / mean_diameter;
        m.push_back(rule == MassRule::Area ? mass * (relative * relative) : mass);
    }
    return m;
}

}  // namespace arches
