// The bad-input corpus (tests/bad_input/): every kind of input tethersim
// reads, malformed in every way seen so far. Each case must exit 2 with one
// line starting "tethersim:" that names the key or file, and write nothing.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "test_files.h"

namespace {

namespace fs = std::filesystem;
using tethersim::testing::Slurp;

struct Case {
  const char* name;
  std::vector<std::string> args;  // @IN: the corpus, @GEN: made here, @OUT: a fresh folder, @WORK: the cwd
  const char* expect;             // a part of the message: the key or the file and what is wrong
  const char* seed = nullptr;     // a corpus folder copied to @OUT first (a sweep folder to resume)
};

const std::string kLongKey(100000, 'k');

// Every input class of issue 11, and every kind of input the program reads.
const std::vector<Case>& Cases() {
  static const std::vector<Case> cases = {
      // Sweep files whose values have the wrong YAML shape (were aborts).
      {"sweep_scale_list", {"sweep", "@IN/sweep_scale_list.yaml", "--out", "@OUT"},
       "sweep_scale_list.yaml:3:53: parameters[0].range.scale: must be a string (got [log])"},
      {"sweep_name_map", {"sweep", "@IN/sweep_name_map.yaml", "--out", "@OUT"}, "sweep_name_map.yaml:1:7: name: must be a string"},
      {"sweep_scenario_list", {"sweep", "@IN/sweep_scenario_list.yaml", "--out", "@OUT"},
       "sweep_scenario_list.yaml:1:11: scenario: must be a string"},
      {"sweep_set_list_item", {"sweep", "@IN/sweep_set_list_item.yaml", "--out", "@OUT"},
       "sweep_set_list_item.yaml:1:7: set[0]: must be a string"},
      {"sweep_nonscalar_key", {"sweep", "@IN/sweep_nonscalar_key.yaml", "--out", "@OUT"},
       "sweep_nonscalar_key.yaml:1:3: keys must be plain names"},
      {"sweep_huge_product", {"sweep", "@IN/sweep_huge_product.yaml", "--out", "@OUT"},
       "sweep_huge_product.yaml:4:5: parameters: expands to more than 1000000 runs"},
      {"sweep_random_seed", {"sweep", "@IN/sweep_random_seed.yaml", "--out", "@OUT"},
       "parameters[0].random.seed: must be a whole number from 0"},
      {"sweep_two_documents", {"sweep", "@IN/sweep_two_documents.yaml", "--out", "@OUT"}, "second YAML document"},
      {"sweep_duplicate_key", {"sweep", "@IN/sweep_duplicate_key.yaml", "--out", "@OUT"},
       "sweep_duplicate_key.yaml:2:1: name: duplicate key"},
      {"sweep_not_utf8", {"sweep", "@GEN/sweep_not_utf8.yaml", "--out", "@OUT"}, "sweep_not_utf8.yaml:5:3: is not UTF-8"},
      {"sweep_missing_file", {"sweep", "@IN/no_such_sweep.yaml", "--out", "@OUT"}, "no_such_sweep.yaml: cannot open"},
      // Sweeps whose runs could not run: the plan is validated before a run starts.
      {"sweep_base_missing", {"sweep", "@IN/sweep_base_missing.yaml", "--out", "@OUT"}, "no_such_scenario.yaml: cannot open"},
      {"sweep_base_folder", {"sweep", "@IN/sweep_base_folder.yaml", "--out", "@OUT"}, "folder_ok: is a folder, not a scenario file"},
      {"sweep_base_typo", {"sweep", "@IN/sweep_base_typo.yaml", "--out", "@OUT"}, "typo_key.yaml:2:3: block.mass_kgg: unknown key"},
      {"sweep_set_unknown_key", {"sweep", "@IN/sweep_set_unknown_key.yaml", "--out", "@OUT"},
       "sweep_set_unknown_key.yaml:1:26: block.mass_kgg: unknown key"},
      {"sweep_set_out_of_range", {"sweep", "@IN/sweep_set_out_of_range.yaml", "--out", "@OUT"},
       "sweep_set_out_of_range.yaml:1:7: block.mass_kg: must be > 0 (got -1)"},
      {"sweep_key_section", {"sweep", "@IN/sweep_key_section.yaml", "--out", "@OUT"},
       "block: must be a section (a map of keys) (in run_0000: block=1)"},
      {"sweep_key_index_beyond", {"sweep", "@IN/sweep_key_index_beyond.yaml", "--out", "@OUT"}, "robots[5].x_m: index 5 is out of range"},
      {"sweep_value_type", {"sweep", "@IN/sweep_value_type.yaml", "--out", "@OUT"},
       "block.mass_kg: must be a number (got 'heavy') (in run_0001: block.mass_kg=heavy)"},
      {"sweep_value_range", {"sweep", "@IN/sweep_value_range.yaml", "--out", "@OUT"},
       "sweep_value_range.yaml:2:10: block.mass_kg: must be > 0 (got -1) (in run_0001"},
      // Sweep and shard folders, and the files inside them.
      {"sweep_resume_bad_plan", {"sweep", "@IN/sweep_ok.yaml", "--out", "@OUT"}, "plan.json:3:1: invalid JSON", "folder_bad_json"},
      {"sweep_resume_bad_summary", {"sweep", "@IN/sweep_ok.yaml", "--out", "@OUT"},
       "run_0000/summary.json:1:32: invalid JSON", "folder_bad_summary"},
      {"sweep_out_not_a_folder", {"sweep", "@IN/sweep_ok.yaml", "--out", "@IN/regular_file.txt"},
       "regular_file.txt: exists and is not a folder"},
      {"merge_bad_plan_json", {"sweep-merge", "@IN/folder_bad_json", "--out", "@OUT"}, "folder_bad_json/plan.json:3:1: invalid JSON"},
      {"merge_plan_types", {"sweep-merge", "@IN/folder_plan_types", "--out", "@OUT"},
       "folder_plan_types/plan.json: name: must be a string (got a number)"},
      {"merge_plan_run_id", {"sweep-merge", "@IN/folder_plan_id", "--out", "@OUT"},
       "folder_plan_id/plan.json: runs[0].id: '../../etc' is not run_<number>"},
      {"merge_bad_summary", {"sweep-merge", "@IN/folder_bad_summary", "--out", "@OUT"},
       "folder_bad_summary/runs/run_0000/summary.json:1:32: invalid JSON"},
      {"merge_summary_types", {"sweep-merge", "@IN/folder_summary_types", "--out", "@OUT"},
       "run_0000/summary.json: complete: must be true or false (got a string)"},
      {"merge_summary_number_overflow", {"sweep-merge", "@IN/folder_summary_number_overflow", "--out", "@OUT"},
       "run_0000/summary.json: invalid JSON: a number is too large for a double"},
      {"merge_different_sweeps", {"sweep-merge", "@IN/folder_ok", "@IN/folder_other_sweep", "--out", "@OUT"},
       "folder_other_sweep: a different sweep from"},
      {"merge_plan_before_0_1", {"sweep-merge", "@IN/folder_plan_old", "--out", "@OUT"},
       "folder_plan_old/plan.json: (the whole file): written by a tethersim before 0.1.0 (no run_count)"},
      {"sweep_resume_plan_before_0_1", {"sweep", "@IN/sweep_ok.yaml", "--out", "@OUT"},
       "plan.json: (the whole file): written by a tethersim before 0.1.0", "folder_plan_old"},
      {"merge_plan_run_of_another_shard", {"sweep-merge", "@IN/folder_plan_wrong_shard", "--out", "@OUT"},
       "runs[0].id: run_0001 is not a run of shard 1/2"},
      {"merge_plan_run_beyond_the_count", {"sweep-merge", "@IN/folder_plan_beyond", "--out", "@OUT"},
       "runs[0].id: run_0005 is beyond the sweep's 1 runs"},
      {"merge_plan_run_id_digits", {"sweep-merge", "@IN/folder_plan_id_digits", "--out", "@OUT"},
       "runs[0].id: 'run_7' is not written as the sweep writes it (run_0007)"},
      {"merge_no_sweep_snapshot", {"sweep-merge", "@IN/folder_no_sweep_yaml", "--out", "@OUT"},
       "folder_no_sweep_yaml: is not a sweep folder (no sweep.yaml)"},
      {"merge_shardings_differ", {"sweep-merge", "@IN/folder_ok", "@IN/folder_shard_of_two", "--out", "@OUT"},
       "folder_shard_of_two: is a shard of 2, "},
      {"merge_values_not_the_sweeps", {"sweep-merge", "@IN/folder_values_differ", "--out", "@OUT"},
       "folder_values_differ/plan.json: runs[0].values: are not run_0000's values in the sweep file"},
      {"merge_shard_twice", {"sweep-merge", "@IN/folder_ok", "@IN/folder_ok", "--out", "@OUT"},
       "folder_ok: holds shard 1/1, as "},
      {"merge_out_is_a_shard", {"sweep-merge", "@IN/folder_ok", "--out", "@IN/folder_ok"},
       "folder_ok: is one of the shard folders; merge into another folder"},
      {"check_more_shards_than_runs", {"sweep", "@IN/sweep_ok.yaml", "--check", "--shards", "5", "--out", "@OUT"},
       "--shards 5: is more than the sweep's 1 runs"},
      {"merge_not_a_sweep_folder", {"sweep-merge", "@IN", "--out", "@OUT"}, "bad_input: is not a sweep folder (no plan.json)"},
      {"merge_shard_is_a_file", {"sweep-merge", "@IN/regular_file.txt", "--out", "@OUT"}, "regular_file.txt: is not a folder"},
      {"merge_out_under_a_file", {"sweep-merge", "@IN/folder_ok", "--out", "@IN/regular_file.txt/merged"},
       "regular_file.txt/merged: cannot create the folder"},
      // Scenario input that was silently ignored.
      {"dotted_key", {"run", "@IN/dotted_key.yaml", "--out", "@OUT"}, "dotted_key.yaml:1:1: block.mass_kg: a key in a file is one name"},
      {"two_documents", {"run", "@IN/two_documents.yaml", "--out", "@OUT"}, "two_documents.yaml:2:1: holds a second YAML document"},
      {"description_map", {"run", "@IN/description_map.yaml", "--out", "@OUT"}, "description_map.yaml:1:14: description: must be a string"},
      {"robot_name_comma", {"run", "@IN/robot_name_comma.yaml", "--out", "@OUT"}, "robots[0].name: must be a name of"},
      {"robot_name_newline", {"run", "@IN/robot_name_newline.yaml", "--out", "@OUT"}, "(got 'robot\\n1')"},
      {"unterminated_quote", {"run", "@IN/unterminated_quote.yaml", "--out", "@OUT"},
       "unterminated_quote.yaml:1:7: a quoted string is not closed"},
      {"unreadable_special_file", {"run", "/proc/self/mem", "--out", "@OUT"}, "/proc/self/mem: cannot read: Input/output error"},
      {"endless_special_file", {"run", "/dev/zero", "--out", "@OUT"}, "/dev/zero: is a character device, not a scenario file"},
      {"scenario_is_a_folder", {"run", "@IN", "--out", "@OUT"}, "bad_input: is a folder, not a scenario file"},
      {"loadall_never_returns", {"run", "@IN/loadall_never_returns.yaml", "--out", "@OUT"},
       "loadall_never_returns.yaml:2:5: a scenario must be a map of keys"},
      {"scenario_typo_key", {"run", "@IN/typo_key.yaml", "--out", "@OUT"}, "typo_key.yaml:2:3: block.mass_kgg: unknown key"},
      // Text that is not UTF-8.
      {"name_not_utf8", {"run", "@GEN/name_not_utf8.yaml", "--out", "@OUT"}, "name_not_utf8.yaml:1:10: is not UTF-8 text (byte 0xe9)"},
      {"description_not_utf8", {"run", "@GEN/description_not_utf8.yaml", "--out", "@OUT"}, "description_not_utf8.yaml:1:15: is not UTF-8"},
      {"set_not_utf8", {"run", "--set", "name=caf\xe9", "--out", "@OUT"}, "--set name=caf\\xe9: is not UTF-8 text"},
      // Names that end up in paths and CSV headers.
      {"name_dotdot", {"run", "@IN/name_dotdot.yaml"}, "name_dotdot.yaml:1:7: name: must be a name of"},
      {"name_absolute", {"run", "@IN/name_absolute.yaml"}, "name_absolute.yaml:1:7: name: must be a name of"},
      {"set_name_path", {"run", "--set", "name=../../x"}, "--set name=../../x: name: must be a name of"},
      {"tether_name_path", {"run", "@IN/tether_name_path.yaml", "--out", "@OUT"}, "tethers[0].name: must be a name of"},
      {"sweep_name_path", {"sweep", "@IN/sweep_name_path.yaml"}, "sweep_name_path.yaml:1:7: name: must be a name of"},
      {"run_out_empty", {"run", "--out", ""}, "--out '': names no folder"},
      {"sweep_out_empty", {"sweep", "@IN/sweep_ok.yaml", "--out", ""}, "--out '': names no folder"},
      {"merge_out_empty", {"sweep-merge", "@IN/folder_ok", "--out", ""}, "--out '': names no folder"},
      // Command-line options and messages.
      {"jobs_negative", {"sweep", "@IN/sweep_ok.yaml", "--jobs", "-1", "--out", "@OUT"}, "--jobs: Value -1 not in range 0 to 4096"},
      {"jobs_not_a_number", {"sweep", "@IN/sweep_ok.yaml", "--jobs", "many", "--out", "@OUT"}, "--jobs"},
      {"shard_trailing_text", {"sweep", "@IN/sweep_ok.yaml", "--shard", "2/3x", "--out", "@OUT"}, "--shard 2/3x: expected K/N"},
      {"shard_three_parts", {"sweep", "@IN/sweep_ok.yaml", "--shard", "1/3/5", "--out", "@OUT"}, "--shard 1/3/5: expected K/N"},
      {"shard_k_beyond_n", {"sweep", "@IN/sweep_ok.yaml", "--shard", "4/3", "--out", "@OUT"}, "--shard 4/3: K must be between 1 and N"},
      {"set_then_positional", {"run", "--set", "duration_s=0.01", "@IN/typo_key.yaml", "--out", "@OUT"},
       "typo_key.yaml:2:3: block.mass_kgg: unknown key"},
      {"set_without_value", {"run", "--set", "block.mass_kg", "--out", "@OUT"}, "--set block.mass_kg: expected key.path=value"},
      // plan-attachments: its keys, a scenario with no task, no output file.
      {"plan_distances_inverted", {"plan-attachments", "@IN/../../scenarios/plan/turn_two_velocity.yaml", "--set", "plan.robot_distance_max_m=0.1", "--out", "@OUT"},
       "plan.robot_distance_max_m: must be at least plan.robot_distance_min_m (0.4 m)"},
      {"plan_unknown_key", {"plan-attachments", "@IN/../../scenarios/plan/turn_two_velocity.yaml", "--set", "plan.robotz=3", "--out", "@OUT"},
       "plan.robotz: unknown key"},
      {"plan_no_controller", {"plan-attachments", "@IN/../../scenarios/plan/turn_two_velocity.yaml", "--set", "control.enabled=false", "--out", "@OUT"},
       "turn_two_velocity.yaml: control.enabled: is false"},
      {"plan_no_out", {"plan-attachments", "@IN/../../scenarios/plan/turn_two_velocity.yaml"}, "--out is required"},
      {"plan_empty_out", {"plan-attachments", "@IN/../../scenarios/plan/turn_two_velocity.yaml", "--out", ""}, "--out '': names no file"},
      // Winch ends: the construction, the rope's length, the mode.
      {"winch_rigid_chain", {"run", "@IN/../../scenarios/winch/hoist.yaml", "--set", "tether.construction=rigid_chain", "--out", "@OUT"},
       "hoist.yaml:13:13: tethers[0].end.type: winch needs tether.construction multibody or tree"},
      {"winch_rope_longer_than_tether", {"run", "@IN/../../scenarios/winch/hoist.yaml", "--set", "tethers[0].end.winch.reel_in_max_m=0.9", "--out", "@OUT"},
       "tethers[0].end.winch.reel_in_max_m: leaves the chain -0.15 m of tether 0.75 m"},
      {"winch_rope_inside_drum", {"run", "@IN/../../scenarios/winch/hoist.yaml", "--set", "tethers[0].end.winch.reel_in_max_m=0.001", "--out", "@OUT"},
       "tethers[0].end.winch.reel_in_max_m: is 0.001 m, less than the drum's radius 0.01 m"},
      {"winch_on_an_unknown_robot", {"run", "@IN/../../scenarios/winch/robot_reel.yaml", "--set", "tethers[0].end.winch_robot=nobody", "--out", "@OUT"},
       "tethers[0].end.winch_robot: no robot named 'nobody' (robots: carrier)"},
      {"winch_on_a_robot_already_holding_a_tether", {"run", "@IN/../../scenarios/winch/rotate_on_robots.yaml", "--set", "tethers[1].end.winch_robot=robot1", "--out", "@OUT"},
       "tethers[1].end.winch_robot: robot 'robot1' already holds tether 'tether1' (one tether per robot)"},
      {"winch_on_a_robot_with_a_drum_point", {"run", "@IN/../../scenarios/winch/robot_reel.yaml", "--set", "tethers[0].end.point_m=[0.5, 0, 0.1]", "--out", "@OUT"},
       "tethers[0].end.point_m: is not read for a drum on robot 'carrier' (end.winch_robot): the drum sits at its hitch"},
      {"winch_with_end_robot", {"run", "@IN/../../scenarios/winch/hoist.yaml", "--set", "tethers[0].end.robot=robot1", "--out", "@OUT"},
       "tethers[0].end.robot: is not read by end.type winch: a drum on a robot is end.winch_robot"},
      {"winch_rope_past_the_block", {"run", "@IN/../../scenarios/winch/hoist.yaml", "--set", "tethers[0].length_m=1.0", "--set", "tethers[0].end.winch.reel_in_max_m=0.745", "--out", "@OUT"},
       "tethers[0].end.winch.reel_in_max_m: is 0.745 m, but the block attachment is 0.75 m from the drum: the rope must leave at least"},
      {"winch_mode_unknown", {"run", "@IN/../../scenarios/winch/hoist.yaml", "--set", "tethers[0].end.winch.mode=fast", "--out", "@OUT"},
       "tethers[0].end.winch.mode: must be one of torque, speed (got 'fast')"},
      {"set_unknown_key", {"run", "--set", "tether.linkz=3", "--out", "@OUT"}, "--set tether.linkz=3: tether.linkz: unknown key"},
      {"set_unclosed_quote", {"run", "--set", "name=\"abc", "--out", "@OUT"}, "name: cannot parse the value: at 1:5: invalid YAML: illegal EOF"},
      {"set_huge_size_blamed_on_it", {"run", "--set", "block.size_m=[1e300,1,1]", "--out", "@OUT"},
       "--set block.size_m=[1e300,1,1]: block.size_m: starts the ends of tether"},
      {"set_long_key_shortened", {"run", "--set", kLongKey + "=1", "--out", "@OUT"}, "... (100000 bytes): unknown key"},
      {"set_control_bytes_escaped", {"run", "--set", "name=a\x1b[31mred", "--out", "@OUT"},
       "--set name=a\\x1b[31mred: name: cannot parse the value: at 1:2: holds a control character, which YAML text cannot (byte 0x1b)"},
      {"file_name_control_bytes", {"run", "@WORK/no\asuch.yaml", "--out", "@OUT"}, "no\\x07such.yaml: cannot open"},
      {"unknown_flag", {"run", "--no-such-flag"}, "--no-such-flag"},
      // The block's body against the tether construction.
      {"block_multibody_rigid_chain",
       {"run", "--set", "tether.construction=rigid_chain", "--set", "block.body=multibody", "--out", "@OUT"},
       "--set block.body=multibody: block.body: multibody needs tether.construction multibody or tree"},
      {"block_rigid_tree", {"run", "--set", "tether.construction=tree", "--set", "block.body=rigid", "--out", "@OUT"},
       "--set block.body=rigid: block.body: rigid cannot be used with tether.construction tree"},
      // The early exit belongs to the iterative multibody solver.
      {"force_tolerance_mlcp", {"run", "--set", "solver.type=dantzig", "--set", "solver.force_tolerance_N=1e-4", "--out", "@OUT"},
       "--set solver.force_tolerance_N=1e-4: solver.force_tolerance_N: is read by solver.type sequential_impulse"},
      {"force_tolerance_rigid_chain",
       {"run", "--set", "tether.construction=rigid_chain", "--set", "solver.force_tolerance_N=1e-4", "--out", "@OUT"},
       "--set solver.force_tolerance_N=1e-4: solver.force_tolerance_N: is read by solver.type sequential_impulse"},
      // The readers of `view`: a run folder's scene.json, summary.json and
      // tables, damaged copies of folder_view_run made by the test (@GEN).
      {"view_scene_not_json", {"view", "@GEN/view_scene_not_json"}, "view_scene_not_json/scene.json:1:2: invalid JSON"},
      {"view_scene_wrong_shape", {"view", "@GEN/view_scene_wrong_shape"}, "view_scene_wrong_shape/scene.json: scenario: is missing"},
      {"view_scene_string_for_number", {"view", "@GEN/view_scene_string_for_number"},
       "scene.json: tethers[0].length_m: must be a number (got a string)"},
      {"view_scene_robot_index", {"view", "@GEN/view_scene_robot_index"},
       "scene.json: tethers[0].end.robot_index: must be a whole number from 0 to 1"},
      {"view_scene_end_type", {"view", "@GEN/view_scene_end_type"},
       "scene.json: tethers[0].end.type: must be one of fixed, force, path, robot, winch (got 'rocket')"},
      {"view_scene_robot_name", {"view", "@GEN/view_scene_robot_name"}, "scene.json: robots[0].name: must be a name of"},
      {"view_summary_string_for_bool", {"view", "@GEN/view_summary_string_for_bool"},
       "view_summary_string_for_bool/summary.json: complete: must be true or false (got a string)"},
      {"view_series_not_finite", {"view", "@GEN/view_series_not_finite"},
       "view_series_not_finite/timeseries.csv:3:2: column block_x_m: is not a finite number"},
      {"view_series_nan", {"view", "@GEN/view_series_nan"},
       "view_series_nan/timeseries.csv:3:2: column block_x_m: is nan, but scene.json's scene needs it"},
      {"view_series_word", {"view", "@GEN/view_series_word"}, "view_series_word/timeseries.csv:3:2: column block_x_m: expected a number"},
      {"view_series_header_not_utf8", {"view", "@GEN/view_series_header_not_utf8"},
       "view_series_header_not_utf8/timeseries.csv:1:8: is not UTF-8 text (byte 0xfe)"},
      {"view_scene_deeply_nested", {"view", "@GEN/view_scene_deeply_nested"},
       "view_scene_deeply_nested/scene.json: nests deeper than 64 levels"},
      {"merge_summary_deeply_nested", {"sweep-merge", "@GEN/merge_summary_deeply_nested", "--out", "@OUT"},
       "run_0000/summary.json: nests deeper than 64 levels"},
      {"view_results_not_utf8", {"view", "@GEN/view_results_not_utf8"}, "view_results_not_utf8/results.csv:2:"},
      {"sweep_resume_run_link", {"sweep", "@IN/sweep_ok.yaml", "--out", "@GEN/sweep_resume_run_link"},
       "sweep_resume_run_link/runs/run_0000: leads outside"},
      {"view_series_short_row", {"view", "@GEN/view_series_short_row"},
       "view_series_short_row/timeseries.csv:2:53: the row ends after 53 numbers; the header has 54 columns"},
      {"view_series_no_time", {"view", "@GEN/view_series_no_time"}, "timeseries.csv:1:1: the first column is not time_s"},
      {"view_series_time_backwards", {"view", "@GEN/view_series_time_backwards"},
       "timeseries.csv:4:1: column time_s: does not increase"},
      {"view_series_missing_column", {"view", "@GEN/view_series_missing_column"},
       "timeseries.csv:1: has no column robot1_heading_rad, which scene.json's scene needs"},
      {"view_series_fifo", {"view", "@GEN/view_series_fifo"}, "view_series_fifo/timeseries.csv: is a FIFO, not a run's time series"},
      // Compressed tables (output.compress) read as the plain ones; a run that kept its summary only.
      {"view_series_gz_truncated", {"view", "@GEN/view_series_gz_truncated"},
       "view_series_gz_truncated/timeseries.csv.gz: is cut short (the gzip data ends before its trailer)"},
      {"view_series_gz_damaged", {"view", "@GEN/view_series_gz_damaged"},
       "view_series_gz_damaged/timeseries.csv.gz: damaged gzip data"},
      {"view_series_gz_not_gzip", {"view", "@GEN/view_series_gz_not_gzip"},
       "view_series_gz_not_gzip/timeseries.csv.gz: is not gzip data"},
      {"view_series_gz_trailing_bytes", {"view", "@GEN/view_series_gz_trailing_bytes"},
       "view_series_gz_trailing_bytes/timeseries.csv.gz: has bytes after the end of its gzip data"},
      {"view_series_gz_word", {"view", "@GEN/view_series_gz_word"},
       "view_series_gz_word/timeseries.csv.gz:3:2: column block_x_m: expected a number"},
      {"view_summary_only", {"view", "@GEN/view_summary_only"}, "view_summary_only: no timeseries.csv, .csv.gz or .partial.csv: nothing to replay"},
      {"run_view_summary_only", {"run", "--set", "duration_s=0.01", "--set", "output.timeseries=false", "--view", "--out", "@OUT"},
       "--view: output.timeseries is false"},
      {"run_links_without_timeseries",
       {"run", "--set", "duration_s=0.01", "--set", "output.timeseries=false", "--set", "output.tether_links=true", "--out", "@OUT"},
       "output.tether_links: needs output.timeseries: true"},
      {"view_page_is_a_folder", {"view", "@GEN/view_page_is_a_folder"}, "view_page_is_a_folder/replay.html: is a folder; view writes a page here"},
      {"view_frame_rate_nan", {"view", "@IN/folder_view_run", "--frame-rate", "nan"}, "--frame-rate: must be a number above 0 and at most 1000"},
      {"view_frame_rate_zero", {"view", "@IN/folder_view_run", "--frame-rate", "0"}, "--frame-rate: must be a number above 0 and at most 1000"},
      {"view_frame_rate_huge", {"view", "@IN/folder_view_run", "--frame-rate", "1e9"}, "--frame-rate: must be a number above 0 and at most 1000"},
      {"view_js_root_missing", {"view", "@IN/folder_view_run", "--js-root", "@GEN/no_such_folder"}, "three/three.min.js: missing; install"},
      // A sweep folder names no path outside itself.
      {"view_sweep_run_outside", {"view", "@GEN/view_sweep_run_outside"},
       "view_sweep_run_outside/results.csv:2:1: run_id: '../../../escaped' is not run_<number>"},
      {"view_sweep_run_symlink", {"view", "@GEN/view_sweep_run_symlink"}, "view_sweep_run_symlink/runs/run_0000: leads outside"},
      {"view_sweep_second_run_damaged", {"view", "@GEN/view_sweep_second_run_damaged"},
       "view_sweep_second_run_damaged/runs/run_0001/summary.json: simulated_s: is missing"},
      {"view_sweep_plan_types", {"view", "@GEN/view_sweep_plan_types"}, "view_sweep_plan_types/plan.json: keys: must be a list (got a string)"},
      // Special files are refused, never waited on.
      {"run_fifo_scenario", {"run", "@GEN/fifo.yaml", "--out", "@OUT"}, "fifo.yaml: is a FIFO, not a scenario file (a regular file)"},
      {"sweep_fifo_file", {"sweep", "@GEN/fifo.yaml", "--out", "@OUT"}, "fifo.yaml: is a FIFO, not a sweep file (a regular file)"},
      {"mesh_fifo", {"run", "--set", "block.shape=mesh", "--set", "block.mesh_file=@GEN/fifo.obj", "--out", "@OUT"},
       "fifo.obj: is a FIFO, not a mesh file (a regular file)"},
      {"merge_summary_fifo", {"sweep-merge", "@GEN/merge_summary_fifo", "--out", "@OUT"}, "run_0000/summary.json: is a FIFO"},
      {"analyze_socket", {"analyze", "@GEN/socket.yaml"}, "socket.yaml: is a socket, not a scenario file"},
      // The key path grammar of --set and sweep keys.
      {"set_empty_part", {"run", "--set", "block..mass_kg=0.2", "--out", "@OUT"},
       "--set block..mass_kg=0.2: block..mass_kg: an empty part between two dots at character 7"},
      {"set_leading_dot", {"run", "--set", ".block.mass_kg=0.3", "--out", "@OUT"}, ".block.mass_kg: a key path must not start with a dot"},
      {"set_trailing_dot", {"run", "--set", "block.mass_kg.=0.3", "--out", "@OUT"}, "block.mass_kg.: a key path must not end with a dot"},
      {"set_index_not_digits", {"run", "--set", "tethers[x].length_m=0.5", "--out", "@OUT"}, "tethers[x].length_m: a list index is 1 to 9 digits"},
      {"set_index_not_closed", {"run", "--set", "tethers[1.length_m=0.5", "--out", "@OUT"}, "'[' is not closed at character 8"},
      {"set_space_in_key", {"run", "--set", "block. mass_kg=0.5", "--out", "@OUT"},
       "block. mass_kg: a part of a key path is a name of letters, digits and '_' or a list index at character 7"},
      {"sweep_key_grammar", {"sweep", "@IN/sweep_key_grammar.yaml", "--out", "@OUT"},
       "sweep_key_grammar.yaml:3:10: parameters[0].key: an empty part between two dots at character 7 (got 'block..mass_kg')"},
      // Options and output paths checked before any work.
      {"plan_out_is_a_folder", {"plan-attachments", "@IN/../../scenarios/plan/turn_two_velocity.yaml", "--out", "@GEN"},
       "gen: is a folder; name the file to write"},
      {"plan_out_under_a_file", {"plan-attachments", "@IN/../../scenarios/plan/turn_two_velocity.yaml", "--out", "@IN/regular_file.txt/plan.yaml"},
       "regular_file.txt/plan.yaml: cannot be written: "},
      {"run_out_under_a_file_before_planning",
       {"run", "@IN/../../scenarios/plan/turn_two_velocity.yaml", "--set", "plan.before_run=true", "--out", "@IN/regular_file.txt/run"},
       "regular_file.txt/run: cannot create the folder: "},
      {"run_as_without_file", {"run", "--as", "x.yaml", "--out", "@OUT"}, "--as x.yaml: needs a scenario file to read"},
      // Bytes YAML text cannot hold.
      {"nul_byte", {"run", "@GEN/nul_byte.yaml", "--out", "@OUT"}, "nul_byte.yaml:1:8: holds a NUL byte, which YAML text cannot (byte 0x00)"},
      {"control_byte", {"run", "@GEN/control_byte.yaml", "--out", "@OUT"},
       "control_byte.yaml:2:4: holds a control character, which YAML text cannot (byte 0x07)"},
      // Outputs that are not files, names too long, names the columns reserve.
      {"plan_out_fifo", {"plan-attachments", "@IN/../../scenarios/plan/turn_two_velocity.yaml", "--out", "@GEN/fifo.yaml"},
       "fifo.yaml: exists and is not a regular file (a device, a FIFO or a socket)"},
      {"plan_out_name_too_long", {"plan-attachments", "@IN/../../scenarios/plan/turn_two_velocity.yaml", "--out", "@GEN/" + std::string(250, 'b') + ".yaml"},
       "the file's name is longer than 240 bytes"},
      {"sweep_out_link_loop", {"sweep", "@IN/sweep_ok.yaml", "--out", "@GEN/loop"}, "loop: is a symbolic link that leads nowhere (or to itself)"},
      {"run_scenario_empty", {"run", "", "--out", "@OUT"}, "scenario '': names no file"},
      {"robot_name_reserved", {"run", "--set", "robots.0.name=block", "--set", "tethers.0.end.robot=block", "--out", "@OUT"},
       "robots[0].name: 'block' is reserved: timeseries.csv's own columns begin with it"},
      {"tether_name_reserved", {"run", "--set", "tethers.1.name=support", "--out", "@OUT"},
       "tethers[1].name: 'support' is reserved"},
      {"view_sweep_stopped", {"view", "@GEN/view_sweep_stopped"}, "view_sweep_stopped: a sweep folder without results.csv (the sweep was stopped)"},
      {"sweep_resume_run_is_a_file", {"sweep", "@IN/sweep_ok.yaml", "--out", "@GEN/sweep_resume_run_is_a_file"},
       "sweep_resume_run_is_a_file/runs/run_0000: is not a folder (a run folder of the sweep)"},
      {"run_view_page_is_a_folder", {"run", "--set", "duration_s=0.01", "--view", "--out", "@GEN/run_view_page_is_a_folder"},
       "run_view_page_is_a_folder/replay.html: is a folder; view writes a page here"},
      // sweep-merge names the key of a type error.
      {"merge_metric_string", {"sweep-merge", "@GEN/merge_metric_string", "--out", "@OUT"},
       "run_0000/summary.json: tethers[0].max_tension_N: must be a number or null (got a string)"},
  };
  return cases;
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t p = 0; (p = s.find(from, p)) != std::string::npos; p += to.size()) s.replace(p, from.size(), to);
  return s;
}

// Every path under dir with its size and bytes: what "nothing written" compares.
std::map<std::string, std::string> Tree(const fs::path& dir) {
  std::map<std::string, std::string> t;
  if (!fs::exists(dir)) return t;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    std::error_code ec;
    if (e.is_symlink(ec)) {
      t[e.path().string()] = "<link to " + fs::read_symlink(e.path(), ec).string() + ">";
    } else {
      t[e.path().string()] = e.is_regular_file(ec) ? Slurp(e.path()) : std::string(e.is_directory(ec) ? "<dir>" : "<special>");
    }
  }
  return t;
}

struct Outcome {
  int status;
  std::string err;
};

Outcome Tethersim(const std::vector<std::string>& args, const fs::path& cwd, const fs::path& err_file) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(TETHERSIM_BINARY));
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(cwd.c_str()) != 0) ::_exit(126);
    const int out = ::open("/dev/null", O_WRONLY);
    const int err = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, STDOUT_FILENO);
    ::dup2(err, STDERR_FILENO);
    ::execv(TETHERSIM_BINARY, argv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  Outcome o{WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), Slurp(err_file)};
  fs::remove(err_file);
  return o;
}

void WriteFile(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

// A copy of the corpus folder `from` as gen/name with, in its file `file`, the
// text `find` replaced by `put` (which must be there: the damage is real).
void Damaged(const fs::path& in, const fs::path& gen, const char* from, const char* name, const char* file,
             const std::string& find, const std::string& put) {
  fs::copy(in / from, gen / name, fs::copy_options::recursive);
  const fs::path p = gen / name / file;
  std::string text = Slurp(p);
  const std::size_t at = text.find(find);
  ASSERT_NE(at, std::string::npos) << name << ": '" << find << "' not in " << p;
  text.replace(at, find.size(), put);
  WriteFile(p, text);
}

void MakeFifo(const fs::path& p) {
  fs::remove(p);
  ASSERT_EQ(::mkfifo(p.c_str(), 0644), 0) << p;
}

// The inputs of the cases that cannot be files in the corpus: FIFOs, a
// socket, symbolic links, bytes a text file cannot hold, damaged copies.
void MakeGenerated(const fs::path& in, const fs::path& gen) {
  WriteFile(gen / "name_not_utf8.yaml", "name: caf\xe9\n");
  WriteFile(gen / "description_not_utf8.yaml", "description: \"\xff\xfe\"\n");
  WriteFile(gen / "sweep_not_utf8.yaml", "name: ok\nparameters:\n  - key: block.mass_kg\n    values: [0.1]\n# \xc3\x28\n");
  WriteFile(gen / "nul_byte.yaml", std::string("name: a\0b\n", 10));
  WriteFile(gen / "control_byte.yaml", "duration_s: 1\nx: \a\n");
  MakeFifo(gen / "fifo.yaml");
  MakeFifo(gen / "fifo.obj");
  {
    const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    const std::string path = (gen / "socket.yaml").string();
    ASSERT_LT(path.size(), sizeof addr.sun_path);
    std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
    ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0) << path;
    ::close(fd);
  }
  const char* run = "folder_view_run";
  Damaged(in, gen, run, "view_scene_not_json", "scene.json", "{", "nope");
  fs::copy(in / run, gen / "view_scene_wrong_shape", fs::copy_options::recursive);
  WriteFile(gen / "view_scene_wrong_shape" / "scene.json", "{\"a\": 1}\n");
  Damaged(in, gen, run, "view_scene_string_for_number", "scene.json", "\"length_m\": ", "\"length_m\": \"long\", \"x\": ");
  Damaged(in, gen, run, "view_scene_robot_index", "scene.json", "\"robot_index\": 0", "\"robot_index\": 7");
  Damaged(in, gen, run, "view_scene_end_type", "scene.json", "\"type\": \"robot\"", "\"type\": \"rocket\"");
  Damaged(in, gen, run, "view_scene_robot_name", "scene.json", "\"name\": \"robot1\"", "\"name\": \"../robot1\"");
  Damaged(in, gen, run, "view_summary_string_for_bool", "summary.json", "\"complete\": true", "\"complete\": \"yes\"");
  Damaged(in, gen, run, "view_series_not_finite", "timeseries.csv", "\n0.02,6.14035701e-08,", "\n0.02,1e999,");
  Damaged(in, gen, run, "view_series_nan", "timeseries.csv", "\n0.02,6.14035701e-08,", "\n0.02,nan,");
  Damaged(in, gen, run, "view_series_word", "timeseries.csv", "\n0.02,6.14035701e-08,", "\n0.02,x,");
  Damaged(in, gen, run, "view_series_header_not_utf8", "timeseries.csv", "time_s,", "time_s,\xfe");
  Damaged(in, gen, run, "view_scene_deeply_nested", "scene.json", "{", "{\"deep\": " + std::string(1000000, '[') + std::string(1000000, ']') + ",");
  Damaged(in, gen, "folder_ok", "merge_summary_deeply_nested", "runs/run_0000/summary.json", "{",
          "{\"deep\": " + std::string(1000000, '[') + std::string(1000000, ']') + ",");
  Damaged(in, gen, "folder_view_sweep", "view_results_not_utf8", "results.csv", "\nrun_0000,0.1,", "\nrun_0000,0.1\xff,");
  fs::copy(in / "folder_ok", gen / "sweep_resume_run_link", fs::copy_options::recursive);
  fs::create_directories(gen / "outside_sweep");
  fs::remove_all(gen / "sweep_resume_run_link" / "runs" / "run_0000");
  fs::create_directory_symlink(gen / "outside_sweep", gen / "sweep_resume_run_link" / "runs" / "run_0000");
  fs::create_directory_symlink(gen / "loop", gen / "loop");
  fs::copy(in / "folder_view_sweep", gen / "view_sweep_stopped", fs::copy_options::recursive);
  fs::remove(gen / "view_sweep_stopped" / "results.csv");
  fs::copy(in / "folder_ok", gen / "sweep_resume_run_is_a_file", fs::copy_options::recursive);
  fs::remove_all(gen / "sweep_resume_run_is_a_file" / "runs" / "run_0000");
  WriteFile(gen / "sweep_resume_run_is_a_file" / "runs" / "run_0000", "not a folder\n");
  fs::create_directories(gen / "run_view_page_is_a_folder" / "replay.html" / "x");
  Damaged(in, gen, run, "view_series_short_row", "timeseries.csv", ",0\n0.02,", "\n0.02,");
  Damaged(in, gen, run, "view_series_no_time", "timeseries.csv", "time_s,", "t_s,");
  Damaged(in, gen, run, "view_series_time_backwards", "timeseries.csv", "\n0.04,", "\n0.01,");
  Damaged(in, gen, run, "view_series_missing_column", "timeseries.csv", "robot1_heading_rad", "robot1_heading_deg");
  fs::copy(in / run, gen / "view_series_fifo", fs::copy_options::recursive);
  MakeFifo(gen / "view_series_fifo" / "timeseries.csv");
  {
    // timeseries.csv as timeseries.csv.gz (gzip -n: no name, no time), then damaged.
    auto gzipped = [&](const char* name) {
      fs::copy(in / run, gen / name, fs::copy_options::recursive);
      const fs::path csv = gen / name / "timeseries.csv";
      EXPECT_EQ(std::system(("gzip -n '" + csv.string() + "'").c_str()), 0);
      return gen / name / "timeseries.csv.gz";
    };
    const fs::path cut = gzipped("view_series_gz_truncated");
    fs::resize_file(cut, fs::file_size(cut) / 2);
    const fs::path damaged = gzipped("view_series_gz_damaged");
    std::string bytes = Slurp(damaged);
    for (std::size_t i = 20; i < 60 && i < bytes.size(); ++i) bytes[i] = static_cast<char>(0xff);
    WriteFile(damaged, bytes);
    WriteFile(gzipped("view_series_gz_not_gzip"), "time_s,block_x_m\n0,0\n");
    const fs::path trailing = gzipped("view_series_gz_trailing_bytes");
    WriteFile(trailing, Slurp(trailing) + "more");
    Damaged(in, gen, run, "view_series_gz_word", "timeseries.csv", "\n0.02,6.14035701e-08,", "\n0.02,x,");
    EXPECT_EQ(std::system(("gzip -n '" + (gen / "view_series_gz_word" / "timeseries.csv").string() + "'").c_str()), 0);
    fs::copy(in / run, gen / "view_summary_only", fs::copy_options::recursive);
    fs::remove(gen / "view_summary_only" / "timeseries.csv");
  }
  fs::copy(in / run, gen / "view_page_is_a_folder", fs::copy_options::recursive);
  fs::create_directories(gen / "view_page_is_a_folder" / "replay.html");
  const char* sweep = "folder_view_sweep";
  Damaged(in, gen, sweep, "view_sweep_run_outside", "results.csv", "\nrun_0000,", "\n../../../escaped,");
  fs::copy(in / sweep, gen / "view_sweep_run_symlink", fs::copy_options::recursive);
  fs::create_directories(gen / "outside");
  fs::remove_all(gen / "view_sweep_run_symlink" / "runs" / "run_0000");
  fs::create_directory_symlink(gen / "outside", gen / "view_sweep_run_symlink" / "runs" / "run_0000");
  {
    // Two runs, the second damaged: no page may be written for the first.
    const fs::path two = gen / "view_sweep_second_run_damaged";
    fs::copy(in / sweep, two, fs::copy_options::recursive);
    fs::copy(two / "runs" / "run_0000", two / "runs" / "run_0001", fs::copy_options::recursive);
    WriteFile(two / "runs" / "run_0001" / "summary.json", "{\"complete\": true}\n");
    std::string results = Slurp(two / "results.csv");
    const std::size_t row = results.find("\nrun_0000,");
    ASSERT_NE(row, std::string::npos);
    std::string second = results.substr(row + 1);
    second.replace(0, 8, "run_0001");
    WriteFile(two / "results.csv", results + second);
  }
  Damaged(in, gen, sweep, "view_sweep_plan_types", "plan.json", "\"keys\": [", "\"keys\": \"block.mass_kg\", \"k\": [");
  fs::copy(in / "folder_ok", gen / "merge_summary_fifo", fs::copy_options::recursive);
  MakeFifo(gen / "merge_summary_fifo" / "runs" / "run_0000" / "summary.json");
  Damaged(in, gen, "folder_ok", "merge_metric_string", "runs/run_0000/summary.json", "\"max_tension_N\": 1.5", "\"max_tension_N\": \"1.5\"");
}

TEST(BadInput, EveryCaseExitsTwoWithOneNamingLineAndWritesNothing) {
  const fs::path in = fs::path(TETHERSIM_SOURCE_DIR) / "tests" / "bad_input";
  const fs::path root = tethersim::testing::FreshTempDir("bad_input", "corpus");
  const fs::path gen = root / "gen";
  fs::create_directories(gen);
  MakeGenerated(in, gen);
  const auto corpus_before = Tree(in);
  for (const Case& c : Cases()) {
    SCOPED_TRACE(c.name);
    const fs::path work = root / c.name, out = work / "out_dir", err = root / "stderr.txt";
    fs::create_directories(work);
    if (c.seed) fs::copy(in / c.seed, out, fs::copy_options::recursive);
    std::vector<std::string> args;
    for (const std::string& a : c.args)
      args.push_back(Replace(Replace(Replace(Replace(a, "@IN", in.string()), "@GEN", gen.string()), "@OUT", out.string()),
                             "@WORK", work.string()));
    const auto before = Tree(root);
    const Outcome o = Tethersim(args, work, err);
    EXPECT_EQ(o.status, 2) << o.err;
    EXPECT_EQ(o.err.rfind("tethersim: ", 0), 0u) << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << "not one line: " << o.err;
    EXPECT_NE(o.err.find(c.expect), std::string::npos) << "expected '" << c.expect << "' in: " << o.err;
    EXPECT_LT(o.err.size(), 1200u) << "too long a message";
    for (std::size_t i = 0; i + 1 < o.err.size(); ++i)
      EXPECT_GE(static_cast<unsigned char>(o.err[i]), 0x20u) << "a raw control byte at " << i << ": " << o.err;
    EXPECT_EQ(Tree(root), before) << "output written";
  }
  EXPECT_EQ(Tree(in), corpus_before) << "a case wrote into the corpus";
  EXPECT_FALSE(fs::exists("/tmp/tethersim_escaped"));
  fs::remove_all(root);
}

// The last-resort handler: an I/O failure no check foresaw is one line, exit 1.
TEST(BadInput, UnforeseenFailureIsOneLineExitOne) {
  const fs::path in = fs::path(TETHERSIM_SOURCE_DIR) / "tests" / "bad_input";
  const fs::path root = tethersim::testing::FreshTempDir("bad_input", "last_resort");
  fs::create_directories(root);
  // A folder where the merge writes plan.json: the rename into place fails.
  fs::create_directories(root / "merged" / "plan.json");
  const Outcome o = Tethersim({"sweep-merge", (in / "folder_ok").string(), "--out", (root / "merged").string()}, root, root / "err.txt");
  EXPECT_EQ(o.status, 1) << o.err;
  EXPECT_EQ(o.err.rfind("tethersim: ", 0), 0u) << o.err;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  EXPECT_NE(o.err.find("cannot rename to"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(root / "merged" / "results.csv"));
  fs::remove_all(root);
}

}  // namespace
