// The drawn size distributions: for 10^5 draws the sample's mean is exactly d,
// its (sd / mean)^2 matches the population's within 3 standard errors of the
// sampling (delta method, from the population's raw moments), and bad input is
// refused by name.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "arches/errors.h"
#include "arches/normal_distribution.h"
#include "arches/size_distribution.h"

using namespace arches;

namespace {

constexpr int32_t kDraws = 100000;

struct Sample {
    double mean = 0.0, cv2 = 0.0, min = 1e300, max = 0.0;
};

Sample draw(const SizeDistributionDef& def, uint64_t seed) {
    Rng rng(seed);
    const std::vector<double> d = draw_diameters(def, kDraws, 1.0, rng);
    Sample s;
    for (double x : d) {
        s.mean += x / kDraws;
        s.min = std::min(s.min, x);
        s.max = std::max(s.max, x);
    }
    double ss = 0.0;
    for (double x : d) ss += (x - s.mean) * (x - s.mean);
    s.cv2 = ss / (kDraws - 1) / (s.mean * s.mean);
    return s;
}

// Y = s^2 / m^2 for n draws from a population with raw moments e[1..4]: its value
// and standard error, Var(Y) = [(mu4 - sigma^4) / m^4 - 4 sigma^2 mu3 / m^5 + 4 sigma^6 / m^6] / n.
void expect_cv2(const Sample& s, const double e[5]) {
    const double m = e[1], var = e[2] - m * m;
    const double mu3 = e[3] - 3 * m * e[2] + 2 * m * m * m;
    const double mu4 = e[4] - 4 * m * e[3] + 6 * m * m * e[2] - 3 * m * m * m * m;
    const double y = var / (m * m);
    const double var_y = ((mu4 - var * var) / std::pow(m, 4) - 4 * var * mu3 / std::pow(m, 5) +
                          4 * var * var * var / std::pow(m, 6)) / kDraws;
    EXPECT_NEAR(s.cv2, y, 3.0 * std::sqrt(var_y)) << "population (sd/mean)^2 " << y;
    EXPECT_NEAR(s.mean, 1.0, 1e-12);  // scaled to the requested mean
}

}  // namespace

TEST(SizeDistribution, BidisperseFractionRatioAndSpread) {
    SizeDistributionDef def;
    def.kind = SizeDistributionKind::Bidisperse;  // 50:50 at 1.4, the 2D glass former
    Rng rng(7);
    const std::vector<double> d = draw_diameters(def, kDraws, 1.0, rng);
    const std::set<double> values(d.begin(), d.end());
    ASSERT_EQ(values.size(), 2u);
    EXPECT_NEAR(*values.rbegin() / *values.begin(), 1.4, 1e-12);
    const double large = static_cast<double>(std::count(d.begin(), d.end(), *values.rbegin())) / kDraws;
    EXPECT_NEAR(large, 0.5, 3.0 * std::sqrt(0.25 / kDraws));  // binomial sampling error
    const double e[5] = {1, 0.5 + 0.5 * 1.4, 0.5 + 0.5 * 1.4 * 1.4, 0.5 + 0.5 * std::pow(1.4, 3),
                         0.5 + 0.5 * std::pow(1.4, 4)};
    expect_cv2(draw(def, 7), e);
    EXPECT_NEAR(size_distribution_cv(def), std::sqrt(e[2] / (e[1] * e[1]) - 1.0), 1e-12);
    EXPECT_NEAR(smallest_relative_diameter(def), 1.0 / 1.2, 1e-12);
}

TEST(SizeDistribution, UniformSpreadAndBounds) {
    SizeDistributionDef def;
    def.kind = SizeDistributionKind::Uniform;
    def.min = 0.8;
    def.max = 1.2;
    double e[5] = {1, 0, 0, 0, 0};
    for (int k = 1; k <= 4; ++k) e[k] = (std::pow(1.2, k + 1) - std::pow(0.8, k + 1)) / ((k + 1) * 0.4);
    const Sample s = draw(def, 8);
    expect_cv2(s, e);
    EXPECT_GE(s.min, 0.8 * 0.99);  // the scale is 1 / (sample mean) = 1 +- 4e-4
    EXPECT_LE(s.max, 1.2 * 1.01);
    EXPECT_NEAR(size_distribution_cv(def), 0.4 / std::sqrt(12.0), 1e-12);
}

TEST(SizeDistribution, TruncatedLognormalSpreadAndTails) {
    SizeDistributionDef def;
    def.kind = SizeDistributionKind::Lognormal;
    def.sigma = 0.2;
    def.cut = 2.0;  // a cut that matters: 4.6 % of a normal lies beyond 2 sigma
    // Raw moments of exp(sigma Z), Z standard normal truncated to [-cut, cut].
    const double z = normal_cdf(2.0) - normal_cdf(-2.0);
    double e[5] = {1, 0, 0, 0, 0};
    for (int k = 1; k <= 4; ++k)
        e[k] = std::exp(0.5 * k * k * 0.04) * (normal_cdf(2.0 - k * 0.2) - normal_cdf(-2.0 - k * 0.2)) / z;
    const Sample s = draw(def, 9);
    expect_cv2(s, e);
    // No grain beyond the cut: exp(+-0.4) of the median, over the mean e[1].
    EXPECT_GE(s.min, std::exp(-0.4) / e[1] * 0.999);
    EXPECT_LE(s.max, std::exp(0.4) / e[1] * 1.001);
    EXPECT_NEAR(smallest_relative_diameter(def), std::exp(-0.4) / e[1], 1e-12);
}

TEST(SizeDistribution, MonodisperseIsExactAndDrawsAreDeterministic) {
    Rng a(3);
    for (double x : draw_diameters(SizeDistributionDef{}, 100, 1.0, a)) EXPECT_EQ(x, 1.0);
    SizeDistributionDef def;
    def.kind = SizeDistributionKind::Lognormal;
    Rng b(5), c(5);
    EXPECT_EQ(draw_diameters(def, 1000, 1.0, b), draw_diameters(def, 1000, 1.0, c));
}

TEST(SizeDistribution, BadInputNamesTheKeyTheValueAndTheRange) {
    auto message = [](const SizeDistributionDef& def) {
        try {
            validate(def);
        } catch (const InvalidParameter& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    SizeDistributionDef d;
    d.kind = SizeDistributionKind::Bidisperse;
    d.ratio = 0.0;
    EXPECT_NE(message(d).find("size_distribution.ratio"), std::string::npos) << message(d);
    d.ratio = 1.4;
    d.fraction = 1.5;
    EXPECT_NE(message(d).find("size_distribution.fraction"), std::string::npos) << message(d);
    d = SizeDistributionDef{};
    d.kind = SizeDistributionKind::Uniform;
    d.min = 1.2;
    d.max = 0.8;
    EXPECT_NE(message(d).find("size_distribution.max"), std::string::npos) << message(d);
    d = SizeDistributionDef{};
    d.kind = SizeDistributionKind::Lognormal;
    d.sigma = -0.1;
    EXPECT_NE(message(d).find("size_distribution.sigma"), std::string::npos) << message(d);
}
