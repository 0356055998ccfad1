#include "coupling/fit_key.hpp"

#include "core/errors.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

namespace abrade::coupling {

namespace fs = std::filesystem;

FitResult fit_key(const FitOptions& o) {
    if (!(o.low > 0 && o.high > o.low))
        throw InputError("--low/--high", 0, "expected 0 < low < high");
    const fs::path root = o.run.output_dir.empty() ? fs::path("runs/fit") : o.run.output_dir;
    nlohmann::json history = nlohmann::json::array();
    FitResult best;
    const auto with_value = [&](double value) {
        RunOptions r = o.run;
        std::ostringstream v;
        v.precision(12);
        v << value;
        r.overrides.push_back(o.key + "=" + v.str());
        r.output_dir = root / ("run_" + std::to_string(best.runs));
        return r;
    };
    // The key and both ends of the bracket are checked before the first run (an
    // unknown key or a value out of its range would otherwise stop the second).
    for (const double end : {o.low, o.high})
        check_case(with_value(end));
    auto evaluate = [&](double value) {
        const RunOptions r = with_value(value);
        const fs::path dir = run_case(r).dir;
        std::ifstream in(dir / "summary.json");
        const auto s = nlohmann::json::parse(in);
        if (!s.contains(o.measure) || !s[o.measure].is_number()) {
            std::string numbers;
            for (const auto& [k, x] : s.items())
                if (x.is_number()) numbers += (numbers.empty() ? "" : ", ") + k;
            throw InputError("--measure", 0,
                             "summary.json has no number '" + o.measure + "'; it has " + numbers);
        }
        const double m = s[o.measure].get<double>();
        history.push_back({{"value", value}, {"measure", m}, {"dir", dir.string()}});
        ++best.runs;
        if (best.runs == 1 || std::abs(m - o.target) < std::abs(best.measure - o.target)) {
            best.value = value;
            best.measure = m;
        }
        return m - o.target;
    };
    double lo = o.low, hi = o.high;
    const double f_lo = evaluate(lo), f_hi = evaluate(hi);
    if ((f_lo > 0) == (f_hi > 0))
        throw InputError("--low/--high", 0,
                         "the target is not bracketed: " + o.measure + " - target is " +
                             std::to_string(f_lo) + " at low and " + std::to_string(f_hi) +
                             " at high");
    const bool rising = f_hi > f_lo;
    while (best.runs < o.max_runs && std::abs(best.measure - o.target) > o.rel_tol * o.target) {
        const double mid = std::sqrt(lo * hi);
        const double f = evaluate(mid);
        ((f > 0) == rising ? hi : lo) = mid;
    }
    std::ofstream(root / "fit.json")
        << nlohmann::json{{"key", o.key},        {"measure", o.measure},    {"target", o.target},
                          {"value", best.value}, {"reached", best.measure}, {"runs", best.runs},
                          {"history", history}}
               .dump(2)
        << "\n";
    return best;
}

} // namespace abrade::coupling
