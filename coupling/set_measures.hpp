#pragma once
// Series of a set from the case file ([measure.NAME]): the displacement from the
// start, the velocity and the force of its elements (mean, min and max of each
// component; force also its sum, the set's resultant) and its temperature (mean,
// min, max), its temperature gradient along z (least squares over the set, start
// positions), the heat conducted into it (a held set's exchange, W) and its strain
// (per axis the least-squares slope of the displacement against the start position), the
// axial stress of its beams and its macro stress (the beams' virial over the set's
// volume), one column each (NAME.quantity_axis_stat), in series.csv and results.h5.
#include "core/body.hpp"
#include "core/case_file.hpp"
#include "core/series_table.hpp"
#include "mechanics/element_state.hpp"

#include "mechanics/cohesive_beams.hpp"
#include <functional>

#include <vector>

namespace abrade::coupling {

/// Before the packing: each measure has a set, and the scene computes what it asks
/// for (mechanics for the motion and force quantities, effect conduction for the
/// thermal ones, effect beams for beam_stress and stress); else InputError at the
/// measure's line.
void check_measure_keys(const core::CaseFile& c, const std::vector<std::string>& effects);

class SetMeasures {
  public:
    /// The case's measures (check_measure_keys passed) on this body; beams: the
    /// scene's cohesive beams (null without), for beam_stress and stress.
    SetMeasures(const core::CaseFile& c, const core::Body& body,
                const mechanics::CohesiveBeams* beams);
    std::vector<core::SeriesColumn> columns() const;
    /// x0: positions at the start; s, temperature: null when the scene has none.
    /// heat_into: the power conducted into a set (null without heat).
    using HeatInto = std::function<double(const std::vector<Index>&)>;
    void add_row(std::vector<double>& row, const mechanics::ElementState* s,
                 const std::vector<Vec3>& x0, const std::vector<double>* temperature,
                 const HeatInto& heat_into) const;
    bool empty() const { return measures_.empty(); }

  private:
    struct Measure {
        std::string name;
        std::vector<Index> set;
        std::vector<std::string> quantities;
        std::vector<Index> beams; ///< with both ends in the set (beam_stress)
        /// stress: the beams with an end in the set, each with its share (1 or 1/2),
        /// and the set's volume
        std::vector<Index> virial_beams;
        std::vector<double> virial_share;
        double volume = 0.0;
    };
    std::vector<Measure> measures_;
    const mechanics::CohesiveBeams* beams_ = nullptr;
};

} // namespace abrade::coupling
