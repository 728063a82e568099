#include "engine/core/rest_criteria.hpp"

#include <cmath>
#include <cstdio>

#include "engine/core/step_stats.hpp"

namespace claydem::engine {
namespace {

void append(std::string& out, const char* format, double a, double b) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, format, a, b);
  if (!out.empty()) out += "; ";
  out += buffer;
}

}  // namespace

RestVerdict checkRest(const RestCriteria& c, const StepStats& st,
                      const std::optional<StressWindow>& stress) {
  RestVerdict v;
  if (!(st.meanForceRatio < c.meanForceRatio))
    append(v.failed, "mean ratio %.2e >= %.0e", st.meanForceRatio, c.meanForceRatio);
  if (!(st.maxForceRatio < c.maxForceRatio))
    append(v.failed, "max ratio %.2e >= %.0e", st.maxForceRatio, c.maxForceRatio);
  if (st.unsupportedBodies > 0) {
    if (!v.failed.empty()) v.failed += "; ";
    v.failed += std::to_string(st.unsupportedBodies) + " unsupported";
  }
  if (!(st.maxDisplacement < c.maxStep))
    append(v.failed, "max step %.2e nm >= %.0e nm", st.maxDisplacement, c.maxStep);
  if (stress) {
    const double error = std::abs(stress->meanTop - stress->target) / stress->target;
    if (!(error < c.stressTolerance))
      append(v.failed, "|<p_top> - target| / target %.3f >= %.3f", error, c.stressTolerance);
  }
  v.atRest = v.failed.empty();
  return v;
}

}  // namespace claydem::engine
