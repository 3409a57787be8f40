// Student's t distribution with `dof` degrees of freedom: CDF and quantile,
// for tests over M replicas (dof = M - 1). Dimensionless.
//
// The CDF is 1/2 plus the integral of the density from 0 to x, by Simpson's
// rule on 4000 intervals in u = arctan(x): the substitution bounds the heavy
// tails of few degrees of freedom. The quantile is bisection on the CDF, kept per
// (p, dof) once computed. Both agree with the tables (12.706, 4.303, 2.776 at
// 97.5 %, dof 1, 2, 4) to 1e-6,
// and with the report's Python twin (tools/report/arches_report/student_t.py),
// which uses the same rule.
#pragma once

namespace arches {

/// P(T <= x) for T ~ t(dof), dof >= 1.
double student_t_cdf(double x, double dof);
/// x with P(T <= x) = p, for 0 < p < 1 and dof >= 1 (throws InvalidParameter otherwise).
double student_t_quantile(double p, double dof);

}  // namespace arches
