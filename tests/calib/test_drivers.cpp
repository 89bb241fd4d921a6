// Driver calibration: the queue-discharge test falls with sigma, and the calibrated sigma
// discharges at the target rate within 2%.
#include "calib/drivers.hpp"

#include "support/fixtures.hpp"

#include <gtest/gtest.h>

using namespace crossroads;

TEST(Drivers, SaturationFlowFallsWithDriverImperfection) {
    auto dir = test::scratch_dir("calib_drivers_measure");
    double perfect = calib::measure_saturation_flow(0.0, dir), sumo_default = calib::measure_saturation_flow(0.5, dir);
    // SUMO's default car on a 50 km/h road: about 1775 veh/h per lane; without imperfection about 2100.
    EXPECT_NEAR(sumo_default, 1775, 60);
    EXPECT_NEAR(perfect, 2100, 60);
    EXPECT_GT(perfect, sumo_default);
}

TEST(Drivers, CalibratedSigmaDischargesAtTheTarget) {
    auto dir = test::scratch_dir("calib_drivers_calibrate");
    auto c = calib::calibrate_sigma(1900, dir);
    EXPECT_FALSE(c.clamped);
    EXPECT_GT(c.sigma, 0.2);
    EXPECT_LT(c.sigma, 0.5);
    EXPECT_NEAR(c.measured, 1900, 0.02 * 1900);
    sumo::XmlElements vtype = calib::default_vtype(c);
    ASSERT_EQ(vtype.size(), 1u);
    EXPECT_STREQ(vtype.nodes().begin()->name(), "vType");
    EXPECT_STREQ(vtype.nodes().begin()->attribute("id").value(), "DEFAULT_VEHTYPE");
    EXPECT_NEAR(vtype.nodes().begin()->attribute("sigma").as_double(), c.sigma, 0.0005);
    // Beyond reach: faster than drivers without imperfection.
    auto beyond = calib::calibrate_sigma(5000, dir);
    EXPECT_TRUE(beyond.clamped);
    EXPECT_DOUBLE_EQ(beyond.sigma, 0.0);
}
