#include "mechanics/time_step.hpp"

#include <cmath>

namespace abrade::mechanics {

CriticalStep critical_time_step(const ElementState& s, const CohesiveBeams* beams,
                                double contact_stiffness) {
    const Index n = s.size();
    std::vector<double> trans(static_cast<size_t>(n), 0.0), rot(static_cast<size_t>(n), 0.0);
    if (beams) {
        const auto& bi = beams->first();
        const auto& bj = beams->second();
        for (Index k = 0; k < beams->size(); ++k) {
            if (beams->broken()[k]) continue;
            const auto st = beams->stiffness(k);
            for (int end = 0; end < 2; ++end) {
                const Index a = end ? bj[k] : bi[k], b = end ? bi[k] : bj[k];
                const double ma = s.mass[a], mb = s.mass[b], ia = s.inertia[a], ib = s.inertia[b];
                const double row_axial = st.axial / ma + st.axial / std::sqrt(ma * mb);
                const double row_shear = st.shear / ma + st.shear / std::sqrt(ma * mb) +
                                         st.coupling / std::sqrt(ma * ia) +
                                         st.coupling / std::sqrt(ma * ib);
                const double row_bend = st.bending / ia + st.bending_far / std::sqrt(ia * ib) +
                                        st.coupling / std::sqrt(ia * ma) +
                                        st.coupling / std::sqrt(ia * mb);
                const double row_twist = st.torsion / ia + st.torsion / std::sqrt(ia * ib);
                trans[a] += std::max(row_axial, row_shear);
                rot[a] += std::max(row_bend, row_twist);
            }
        }
    }
    CriticalStep out;
    for (Index i = 0; i < n; ++i) {
        // A contact (with the plane or another element) adds 2 k / m at most.
        const double t = trans[i] + 2.0 * contact_stiffness / s.mass[i];
        for (const bool r : {false, true}) {
            const double lambda = r ? rot[i] : t;
            if (lambda <= 0) continue;
            const double dt = 2.0 / std::sqrt(lambda);
            if (dt < out.dt) out = {dt, i, r};
        }
    }
    return out;
}

} // namespace abrade::mechanics
