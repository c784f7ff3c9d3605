#pragma once
// `quadevo study summarize DIR`: one row per run of a study, measured from the
// run's own files and a replay of its best genome (docs/study.md), written as
// DIR/summary.csv; DIR/summary.md and DIR/index.html are made from the rows
// alone, so the tables can be regenerated from a committed summary.csv.
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace quadevo {

struct SummaryRow {
  std::string group, run;            // run = GROUP-sSEED
  std::uint64_t seed = 0;
  std::string status;                // finished | unfinished | not started
  int generations_done = -1;         // -1: no generation yet
  std::string terrain, coupling, engine;
  int individuals = 0, generations = 0;  // the budget: N_ind x N_gen
  std::int64_t episodes = 0;         // requested
  std::int64_t simulated = 0;
  double wall_seconds = 0.0;
  // The best bacterium (best.json), replayed in the run's world.
  double best_fitness = NAN;
  int joints = 0;
  std::string neurons_per_joint;     // "2;2"
  int total_neurons = 0;             // on 4 legs
  double distance = NAN, tilt = NAN; // m, deg
  bool fell = false;
  double cost_multiply_adds = NAN;   // against the conventional CPG: 32 neurons on 16 joints
  double cost_neurons = NAN;         // neurons against 2 per joint on 3 joints x 4 legs = 24
  std::optional<double> period;      // s, of P1's joint signal
  std::optional<double> phase_p1_p3, phase_p2_p4, phase_p1_p2;  // cycles in [0, 1)
  bool open_loop_oscillates = false; // Θ swings with the sensors at 0
  double open_loop_swing = 0.0;      // largest peak-to-peak Θ of P1 then
  std::optional<double> ode_distance;  // MuJoCo runs: the best genome replayed in ODE
  std::optional<bool> ode_fell;
  std::string algorithm = "bacterial";  // bp.algorithm
  std::int64_t budget = 0;              // bp.budget, episodes requested (0 = none)
  double episode_seconds = 10.0;        // T of every episode
  // Episodes requested until the best of a generation first walked: at least
  // 0.2 m/s (2 m in 10 s) without a fall; none if it never did.
  std::optional<std::int64_t> episodes_to_walk;
  std::string description;  // the group's, from the study file
  std::string seed_from;    // the group whose same-seed best each run started from (a curriculum step)
  // The gait measures of the replay in the run's world (eval/gait_measures.hpp;
  // with adapt.extra_terrains, of the first terrain's episode); no cost of
  // transport without 1 cm of forward distance; none in a row without a replay.
  std::optional<double> stride_hz, duty_factor, cost_of_transport, slip_share;  // Hz, share, 1, share
  std::optional<double> mujoco_distance;  // ODE runs: the best genome replayed in MuJoCo
  std::optional<bool> mujoco_fell;
  // With the study's `battery = true` (docs/study.md#transfer): the best
  // replayed in the first five transfer cases (deploy/robustness.hpp's
  // transfer_cases; the sixth, the other engine, is the column above), in
  // kBatteryCases' order: distance (m) and fell. None without the key, and for
  // an adaptive-loop entry (its episode is not the genome's alone).
  std::array<std::optional<double>, 5> battery_distance;
  std::array<std::optional<bool>, 5> battery_fell;
  // The stability number of Fig. 11: the slope of the least-squares return
  // map through successive pitch maxima of the replay after its transient
  // (report/analysis.hpp's fit_return_map); |slope| < 1: the maxima are drawn
  // to a fixed point. None with fewer than 3 maxima.
  std::optional<double> pitch_return_slope;
  std::string pool;  // the group's pool (StudyGroup::pool), "" = none
};

// The CSV names of the five battery cases (SummaryRow::battery_distance).
inline constexpr std::array<const char*, 5> kBatteryCases = {"delay_20ms", "weak_servos", "slippery", "payload_25pct",
                                                             "tilt_noise_3deg"};

// A best's replay in the engine it was not evolved in: (distance m, fell),
// ODE's for a MuJoCo run and MuJoCo's for an ODE run; none if not replayed.
std::optional<std::pair<double, bool>> other_engine_replay(const SummaryRow& row);

// It walks (is_walking_gait) in its own world and still does in the other
// engine, covering at least kKeepsWalking of its own distance there.
inline constexpr double kKeepsWalking = 0.7;
bool keeps_walking_in_other_engine(const SummaryRow& row);

// The walking gait of the optimiser comparison: >= 0.2 m/s over T without a fall.
bool is_walking_gait(double distance, bool fell, double episode_seconds);

// Whether the best keeps walking in a case that gave (distance, fell): it walks
// in its own world and in the case, covering kKeepsWalking of its own distance.
bool keeps_walking(const SummaryRow& row, double distance, bool fell);
// Of the six transfer cases (five battery cases, then the other engine), in
// how many the best keeps walking; none without battery data.
std::optional<int> transfer_cases_kept(const SummaryRow& row);

// The body pitch of a best's replay in its run's world, for the summary's
// Figs. 10 and 11: its last 3 s, every other control sample (deg), and the
// Poincaré section maxima of the whole replay after its start-up transient
// (deg), the points whose return map gives pitch_return_slope.
struct BestTilt {
  std::string group, run;
  double dt = 0.02;    // s between pitch samples
  double from = 0.0;   // s: the time of pitch_deg[0]
  std::vector<double> pitch_deg, maxima_deg;
};

// Rows of every cell of the study in DIR (replays each best genome); with
// `tilts`, also the pitch of each best replayed, in the rows' order.
std::vector<SummaryRow> summarize_study(const std::filesystem::path& dir, std::vector<BestTilt>* tilts = nullptr);

std::string summary_csv(const std::vector<SummaryRow>& rows);
std::vector<SummaryRow> parse_summary_csv(const std::string& text, const std::string& source_name);

// Markdown of the study's tables: per group mean ± sd and min–max, the runs,
// and the paper's claims against the measurements. Only from the rows.
std::string summary_markdown(const std::vector<SummaryRow>& rows, const std::string& title);

// Writes DIR/summary.csv, DIR/summary.md and DIR/index.html (with its
// figures: best fitness against episodes, and the structure per generation,
// median and range over the seeds of each group; every best's pitch and its
// return map, Figs. 10 and 11).
void write_study_summary(const std::filesystem::path& dir);

}  // namespace quadevo
