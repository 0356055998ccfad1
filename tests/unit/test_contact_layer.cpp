// The contact layer's temperature (coupling/heat_stage.hpp): the volume-weighted mean
// over the grain's elements within a depth of its lowest point; third body and removed
// elements are not the grain.
#include "coupling/heat_stage.hpp"
#include "mechanics/element_state.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace abrade;

TEST(ContactLayer, VolumeWeightedMeanOfTheGrainsLowestLayer) {
    // Lowest points at 0.5, 0.0 (third body), 1.0, 1.2, 3.0 (above the layer), 0.8
    // (removed); the grain's lowest is 0.5, so the layer (depth 1) ends at 1.5.
    const std::vector<Vec3> x{{0, 0, 1.5}, {0, 0, 1.0}, {0, 0, 3.0},
                              {0, 0, 3.2}, {0, 0, 5.0}, {0, 0, 1.8}};
    const std::vector<double> r{1.0, 1.0, 2.0, 2.0, 2.0, 1.0};
    const std::vector<double> t{400.0, 9000.0, 300.0, 350.0, 800.0, 9000.0};
    std::vector<unsigned char> fixed(6, 0), third(6, 0);
    third[1] = 1;
    fixed[5] = mechanics::Removed;
    const double mean = coupling::contact_layer_temperature(x, r, fixed, third, t, 1.0);
    EXPECT_DOUBLE_EQ(mean, (1.0 * 400.0 + 8.0 * 300.0 + 8.0 * 350.0) / 17.0);
    // Nothing of the grain left: no reading.
    std::fill(third.begin(), third.end(), 1);
    EXPECT_TRUE(std::isnan(coupling::contact_layer_temperature(x, r, fixed, third, t, 1.0)));
}
