// The search space of `quadevo adapt tune` (tune/tune.hpp): every point is a
// valid setting, the starting settings are a point, and the written [adapt]
// file reads back as the run config's reader reads it, to the same values.
#include <gtest/gtest.h>

#include <cmath>

#include "config/run_config.hpp"
#include "core/rng.hpp"
#include "tune/tune.hpp"

namespace quadevo::test {
namespace {

std::vector<double> random_point(std::uint64_t i) {
  Rng rng = Rng::stream(7, {i});
  std::vector<double> u(tuned_keys().size());
  for (double& x : u) x = rng.uniform();
  return u;
}

TEST(TuneSpace, EveryPointIsAValidSettingAndTheDependentKeysAreOffWithoutTheirKey) {
  for (std::uint64_t i = 0; i < 2000; ++i) {
    const AdaptOptions o = decode_tuned(random_point(i), AdaptOptions{});
    EXPECT_NO_THROW(validate_estimator_params(o.estimator, "point")) << i;
    EXPECT_NO_THROW(validate_switch_params(o.switching, "point")) << i;
    if (!o.switching.hold_steeper_slope) {
      EXPECT_FALSE(o.switching.crest_to_gentler_slope);
      EXPECT_EQ(o.switching.crest_hold_seconds, 0.0);
    }
    if (o.switching.stand_before_steeper_seconds == 0.0) {
      EXPECT_EQ(o.switching.stand_on_pitch_deg, 0.0);
      EXPECT_EQ(o.switching.stand_crouch_rad, 0.0);
    }
  }
  // The corners too: u = 0 and u = 1 everywhere.
  for (double c : {0.0, 1.0}) {
    const AdaptOptions o = decode_tuned(std::vector<double>(tuned_keys().size(), c), AdaptOptions{});
    EXPECT_NO_THROW(validate_estimator_params(o.estimator, "corner"));
    EXPECT_NO_THROW(validate_switch_params(o.switching, "corner"));
  }
}

TEST(TuneSpace, TheDefaultsAndTheSlopeCourseSettingsArePoints) {
  AdaptOptions slope;  // configs/adapt/slope-courses.toml
  slope.estimator.incline_window_seconds = 0.5;
  slope.estimator.slope_from_rough_dwell_seconds = 0.3;
  slope.switching.hold_steeper_slope = true;
  slope.switching.crest_to_gentler_slope = true;
  slope.switching.crest_hold_seconds = 8.0;
  slope.switching.handover = Handover::kFresh;
  slope.switching.stand_before_steeper_seconds = 1.5;
  slope.switching.stand_on_pitch_deg = 10.0;
  slope.switching.stand_crouch_rad = 0.2;
  for (const AdaptOptions& want : {AdaptOptions{}, slope}) {
    const AdaptOptions got = decode_tuned(encode_tuned(want), AdaptOptions{});
    const auto a = tuned_json(want), b = tuned_json(got);
    for (const auto& [key, value] : a.items()) {
      if (value.is_number()) EXPECT_NEAR(b[key].get<double>(), value.get<double>(), 1e-12) << key;
      else EXPECT_EQ(b[key], value) << key;
    }
  }
}

TEST(TuneSpace, TheAdaptFileReadsBackExactly) {
  for (std::uint64_t i = 0; i < 50; ++i) {
    const AdaptOptions o = decode_tuned(random_point(i), AdaptOptions{});
    const RunConfig c = parse_config(tuned_adapt_toml(o, "a comment\nof two lines"), "adapt.toml");
    AdaptOptions back;
    back.estimator = c.adapt.estimator;
    back.switching = c.adapt.switching;
    EXPECT_EQ(tuned_json(back), tuned_json(o)) << i;
  }
}

TEST(TuneScore, ACrossingOutweighsAnyDistance) {
  EXPECT_LT(course_set_score(3, 0.0), course_set_score(2, 99.0));
  EXPECT_LT(course_set_score(2, 5.0), course_set_score(2, 4.0));
}

}  // namespace
}  // namespace quadevo::test
