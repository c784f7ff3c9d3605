// The report and the replay page in headless Chromium, used as a person would
// (tests/report/browser_check.mjs): no console error, no network request,
// every figure shown, the 3D canvas drawn, the slider moves the robot, Play
// plays. Screenshots are kept in <build>/test-artifacts/. Skipped where
// /usr/bin/chromium, node or viewer/node_modules is absent.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "common/ci.hpp"
#include "report/report.hpp"
#include "report/report_test_util.hpp"
#include "report/tools.hpp"

namespace quadevo::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Under CI=true a missing Chromium, node or viewer/node_modules fails these tests (common/ci.hpp).
const char* kChromium = "/usr/bin/chromium";

fs::path playwright_dir() { return viewer_dir() / "node_modules" / "playwright-core"; }

// Why the browser test cannot run here, or "".
std::string skip_reason() {
  if (!fs::exists(kChromium))
    return std::string("headless Chromium test skipped: ") + kChromium +
           " is absent (install Debian's chromium: `apt-get install chromium`; scripts/setup.sh does)";
  if (!report::find_program("node")) return "headless Chromium test skipped: node is absent (apt-get install nodejs)";
  if (!fs::is_regular_file(playwright_dir() / "index.mjs") ||
      !fs::is_regular_file(viewer_dir() / "node_modules/three/build/three.module.js"))
    return "headless Chromium test skipped: viewer/node_modules is absent (run `npm ci --prefix viewer`; scripts/setup.sh does)";
  return "";
}

fs::path artifacts() {
  const fs::path d = fs::path(QUADEVO_BINARY).parent_path() / "test-artifacts";
  fs::create_directories(d);
  return d;
}

// PNG width and height from its IHDR chunk; {0, 0} if it is no PNG.
std::pair<int, int> png_size(const fs::path& p) {
  const std::string b = slurp(p);
  if (b.size() < 24 || b.compare(1, 3, "PNG") != 0) return {0, 0};
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(b[at]) << 24) | (static_cast<unsigned char>(b[at + 1]) << 16) |
           (static_cast<unsigned char>(b[at + 2]) << 8) | static_cast<unsigned char>(b[at + 3]);
  };
  return {static_cast<int>(be32(16)), static_cast<int>(be32(20))};
}

json open_in_chromium(const fs::path& page, const fs::path& shot) {
  const fs::path out = shot.parent_path() / (shot.stem().string() + ".json");
  const fs::path err = shot.parent_path() / (shot.stem().string() + ".stderr");
  const std::string cmd = "node " + (fs::path(QUADEVO_SOURCE_DIR) / "tests/report/browser_check.mjs").string() + " " +
                          page.string() + " " + shot.string() + " " + playwright_dir().string() + " >" + out.string() +
                          " 2>" + err.string() + " </dev/null";
  const int raw = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(raw), 0) << slurp(err);
  try {
    return json::parse(slurp(out));
  } catch (const std::exception& e) {
    ADD_FAILURE() << "browser_check.mjs printed no JSON: " << e.what() << "\n" << slurp(out) << slurp(err);
    return json::object();
  }
}

void expect_replay_works(const json& r) {
  ASSERT_TRUE(r.value("ok", false)) << r.dump(1);
  EXPECT_TRUE(r["console_errors"].empty()) << r["console_errors"].dump(1);
  EXPECT_TRUE(r["page_errors"].empty()) << r["page_errors"].dump(1);
  EXPECT_TRUE(r["requests_blocked"].empty()) << "the page fetched from the network: " << r["requests_blocked"].dump();
  ASSERT_TRUE(r["has_replay"].get<bool>());
  EXPECT_EQ(r["replay_ready"], 1) << r.value("replay_status", "");
  EXPECT_EQ(r["bodies"], 13);
  // A drawn frame: the robot and the ground, not a blank canvas.
  EXPECT_GT(r["canvas"]["colours"].get<int>(), 20) << r["canvas"];
  EXPECT_GT(r["canvas"]["non_sky_fraction"].get<double>(), 0.2) << r["canvas"];
  // Clicking three quarters along the slider jumps there, and the robot moves.
  EXPECT_NEAR(r["slider"]["time"].get<double>(), 0.75 * r["duration"].get<double>(), 0.1 * r["duration"].get<double>())
      << r["slider"];
  EXPECT_GT(r["slider"]["moved"].get<double>(), 0.05) << r["slider"];
  EXPECT_GT(r["slider"]["changed_pixels_fraction"].get<double>(), 0.02) << r["slider"];
  EXPECT_NE(r["slider"]["clock"].get<std::string>().find(" s / "), std::string::npos);
  // Play plays.
  EXPECT_TRUE(r["play"]["playing"].get<bool>());
  EXPECT_GT(r["play"]["advanced"].get<double>(), 0.05) << r["play"];
  EXPECT_GT(r["play"]["renders"].get<int>(), 0) << r["play"];
}

TEST(Browser, ReportLoadsWithEveryFigureAndAWorkingReplay) {
  if (const std::string why = skip_reason(); !why.empty()) QUADEVO_SKIP_UNLESS_CI(why);
  const fs::path run = walking_run("browser", 4.0, true);
  report::ReportOptions o;
  o.run_dir = run;
  o.viewer_dir = viewer_dir();
  const report::ReportResult rr = report::write_report(o);
  ASSERT_TRUE(rr.replay);
  const fs::path shot = artifacts() / "report.png";
  fs::remove(shot);
  const json r = open_in_chromium(rr.index_html, shot);
  expect_replay_works(r);
  EXPECT_EQ(r["figures"].get<std::vector<std::string>>(), rr.figures);
  EXPECT_EQ(r["figures"].size(), 8u);
  EXPECT_TRUE(r["broken_figures"].empty()) << r["broken_figures"];
  // The hand-made run has no checkpoint and no history/: the page says so.
  EXPECT_EQ(r["missing_box"].size(), rr.missing.size()) << r["missing_box"];
  EXPECT_NE(r["title"].get<std::string>().find("quadevo run report"), std::string::npos);
  // The screenshots a person would look at.
  EXPECT_EQ(png_size(shot), std::make_pair(1200, 900));
  EXPECT_EQ(png_size(artifacts() / "report_replay.png"), std::make_pair(1200, 900));
  EXPECT_GT(fs::file_size(artifacts() / "report_replay.png"), 30000u);
}

TEST(Browser, ReplayPageOfAnyGenome) {
  if (const std::string why = skip_reason(); !why.empty()) QUADEVO_SKIP_UNLESS_CI(why);
  const fs::path run = walking_run("browser_replay", 3.0, false);
  const fs::path html = run / "replay.html";
  const CommandResult c = run_quadevo("replay " + (run / "best.json").string() + " --terrain rough --seconds 3 --html " +
                                      html.string());
  ASSERT_EQ(c.status, 0) << c.err;
  const fs::path shot = artifacts() / "replay.png";
  const json r = open_in_chromium(html, shot);
  expect_replay_works(r);
  EXPECT_EQ(png_size(shot), std::make_pair(1200, 900));
}

TEST(Browser, AdaptReplayMarksTheSwitchesOnItsTimeline) {
  if (const std::string why = skip_reason(); !why.empty()) QUADEVO_SKIP_UNLESS_CI(why);
  const fs::path dir = artifacts();
  const fs::path html = dir / "adapt.html";
  fs::remove(html);
  // Course B of the adaptive study (quadevo adapt): the committed library switches on it.
  const CommandResult c = run_quadevo("adapt " + (fs::path(QUADEVO_SOURCE_DIR) / "tests/data/library/library.json").string() +
                                      " --terrain 'course:flat(3m),rough:seed=1(3m),slope:5(3m),flat(3m)' --seconds 36 --html " +
                                      html.string());
  ASSERT_EQ(c.status, 0) << c.err;
  const json printed = json::parse(c.out);
  EXPECT_EQ(printed["html"], html.string());
  const auto& switches = printed["switches"];
  ASSERT_GE(switches.size(), 2u) << printed.dump();

  const json r = open_in_chromium(html, dir / "adapt.png");
  expect_replay_works(r);
  ASSERT_TRUE(r.contains("timeline")) << "the page shows no timeline";
  const json& tl = r["timeline"];
  // One mark per switch that `adapt` printed, at its time.
  ASSERT_EQ(tl["drawn_marks"].get<std::size_t>(), switches.size());
  for (std::size_t i = 0; i < switches.size(); ++i)
    EXPECT_NEAR(tl["switch_times"][i].get<double>(), switches[i]["time"].get<double>(), 1e-6);
  EXPECT_EQ(tl["rows"].size(), 4u) << tl["rows"];  // controller, estimate, ground, switches
  EXPECT_GE(tl["spans"].get<int>(), static_cast<int>(switches.size()) + 1 + 3);
  // Clicking the last mark jumps to that switch, and the page says who drives now.
  const json& last = switches.back();
  EXPECT_NEAR(tl["clicked"]["time"].get<double>(), last["time"].get<double>(), 1e-6) << tl;
  EXPECT_TRUE(tl["clicked"]["current"].get<bool>()) << tl;
  const std::string text = tl["clicked"]["text"];
  EXPECT_NE(text.find("controller: " + last["to"].get<std::string>()), std::string::npos) << text;
  EXPECT_NE(text.find("blending " + last["from"].get<std::string>()), std::string::npos) << text;
  EXPECT_NE(tl["clicked"]["title"].get<std::string>().find(last["from"].get<std::string>()), std::string::npos);
  EXPECT_EQ(png_size(dir / "adapt_switch.png"), std::make_pair(1200, 900));
}

}  // namespace
}  // namespace quadevo::test
