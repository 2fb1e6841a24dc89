#include "core/comfort/pmv.h"

#include <cmath>
#include <fmt/format.h>

#include "core/util/range_check.h"

namespace plugtherm::comfort {
namespace {

constexpr double kWattsPerMet = 58.15;
constexpr double kM2KPerWattPerClo = 0.155;

// std::pow with a constant exponent is a general pow call (a fifth of a decision's time);
// these agree with it to the last bit or two, far inside the iteration's tolerance.
double Pow4(double x) {
  const double x2 = x * x;
  return x2 * x2;
}
double FourthRoot(double x) { return std::sqrt(std::sqrt(x)); }

// The domain where Annex D's program gives an answer (far wider than ISO 7730's ranges, which
// are only flagged): indoor air from -50 to 70 C, surfaces to 110 C (a sauna's), and no negative
// speed, clothing or work. Beyond 70 C the clothing iteration stops converging.
Status CheckDomain(const PmvInputs& in) {
  if (Status s = CheckRanges({{"air_temp_c", in.air_temp_c, -50, 70},
                              {"mean_radiant_temp_c", in.mean_radiant_temp_c, -60, 110},
                              {"relative_air_speed_m_s", in.relative_air_speed_m_s, 0, 10},
                              {"relative_humidity_pct", in.relative_humidity_pct, 0, 100},
                              {"metabolic_rate_met", in.metabolic_rate_met, 0.1, 10},
                              {"clothing_clo", in.clothing_clo, 0, 5},
                              {"external_work_met", in.external_work_met, 0, 10}},
                             "pmv");
      !s.ok())
    return s;
  if (in.metabolic_rate_met <= in.external_work_met)
    return Status::InvalidArgument("pmv: metabolic_rate_met must exceed external_work_met");
  return Status::Ok();
}

// The first quantity outside ISO 7730 section 4.1, or "" when all are inside.
std::string RangeViolation(const PmvInputs& in, double vapour_pressure_pa) {
  if (in.air_temp_c < 10 || in.air_temp_c > 30) return fmt::format("air_temp_c {} outside 10-30", in.air_temp_c);
  if (in.mean_radiant_temp_c < 10 || in.mean_radiant_temp_c > 40)
    return fmt::format("mean_radiant_temp_c {} outside 10-40", in.mean_radiant_temp_c);
  if (in.relative_air_speed_m_s > 1) return fmt::format("relative_air_speed_m_s {} outside 0-1", in.relative_air_speed_m_s);
  if (in.metabolic_rate_met < 0.8 || in.metabolic_rate_met > 4)
    return fmt::format("metabolic_rate_met {} outside 0.8-4", in.metabolic_rate_met);
  if (in.clothing_clo > 2) return fmt::format("clothing_clo {} outside 0-2", in.clothing_clo);
  if (vapour_pressure_pa > 2700) return fmt::format("water vapour pressure {:.0f} Pa outside 0-2700", vapour_pressure_pa);
  return "";
}

}  // namespace

double PpdFromPmv(double pmv) {
  return 100.0 - 95.0 * std::exp(-0.03353 * Pow4(pmv) - 0.2179 * pmv * pmv);
}

Result<PmvResult> ComputePmv(const PmvInputs& in, RangePolicy policy) {
  if (Status s = CheckDomain(in); !s.ok()) return s;

  const double ta = in.air_temp_c;
  const double tr = in.mean_radiant_temp_c;
  // Annex D: water vapour pressure from RH with its saturation formula, in Pa.
  const double pa = in.relative_humidity_pct * 10.0 * std::exp(16.6536 - 4030.183 / (ta + 235.0));
  const double icl = kM2KPerWattPerClo * in.clothing_clo;
  const double m = in.metabolic_rate_met * kWattsPerMet;
  const double w = in.external_work_met * kWattsPerMet;
  const double mw = m - w;
  const double fcl = icl <= 0.078 ? 1.0 + 1.29 * icl : 1.05 + 0.645 * icl;
  const double hcf = 12.1 * std::sqrt(in.relative_air_speed_m_s);
  const double taa = ta + 273.0;
  const double tra = tr + 273.0;

  // Clothing surface temperature by the Annex D fixed-point iteration.
  const double tcla = taa + (35.5 - ta) / (3.5 * icl + 0.1);
  const double p1 = icl * fcl;
  const double p2 = p1 * 3.96;
  const double p3 = p1 * 100.0;
  const double p4 = p1 * taa;
  const double p5 = 308.7 - 0.028 * mw + p2 * Pow4(tra / 100.0);
  double xn = tcla / 100.0;
  double xf = tcla / 50.0;
  double hc = hcf;
  int n = 0;
  while (std::fabs(xn - xf) > 0.00015) {
    xf = (xf + xn) / 2.0;
    const double hcn = 2.38 * FourthRoot(std::fabs(100.0 * xf - taa));
    hc = hcf > hcn ? hcf : hcn;
    xn = (p5 + p4 * hc - p2 * Pow4(xf)) / (100.0 + p3 * hc);
    if (++n > 150) return Status::Internal("pmv: clothing temperature iteration did not converge");
  }
  const double tcl = 100.0 * xn - 273.0;

  const double hl1 = 3.05 * 0.001 * (5733.0 - 6.99 * mw - pa);           // skin diffusion
  const double hl2 = mw > kWattsPerMet ? 0.42 * (mw - kWattsPerMet) : 0;  // sweating
  const double hl3 = 1.7e-5 * m * (5867.0 - pa);                          // latent respiration
  const double hl4 = 0.0014 * m * (34.0 - ta);                            // dry respiration
  const double hl5 = 3.96 * fcl * (Pow4(xn) - Pow4(tra / 100.0));  // radiation
  const double hl6 = fcl * hc * (tcl - ta);                               // convection
  const double ts = 0.303 * std::exp(-0.036 * m) + 0.028;

  PmvResult r;
  r.pmv = ts * (mw - hl1 - hl2 - hl3 - hl4 - hl5 - hl6);
  if (!std::isfinite(r.pmv)) return Status::Internal("pmv: result is not finite");
  r.ppd_pct = PpdFromPmv(r.pmv);
  r.out_of_range_reason = RangeViolation(in, pa);
  if (r.out_of_range_reason.empty() && std::fabs(r.pmv) > 2.0)
    r.out_of_range_reason = fmt::format("pmv {:.2f} outside -2..+2", r.pmv);
  r.out_of_range = !r.out_of_range_reason.empty();
  if (r.out_of_range && policy == RangePolicy::kStrict)
    return Status::OutOfRange("pmv: " + r.out_of_range_reason);
  return r;
}

}  // namespace plugtherm::comfort
