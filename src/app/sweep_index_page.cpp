// The index page of a sweep: results.csv as a sortable table whose rows link
// each run's replay.
#include <algorithm>
#include <set>

#include "json_input.h"
#include "run_folder_input.h"
#include "tethersim/app/sweep_folder.h"
#include "tethersim/scenario/input_error.h"
#include "tethersim/scenario/input_file.h"
#include "tethersim/scenario/name_rule.h"
#include "view_pages.h"

namespace tethersim {
namespace {


// The fields of one CSV record (RFC 4180 quoting); *pos moves past it.
std::vector<std::string> CsvRecord(const std::string& text, std::size_t* pos) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  std::size_t i = *pos;
  for (; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c == '\n') {
      ++i;
      break;
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  *pos = i;
  return fields;
}

}  // namespace

SweepTable ParseSweepTable(const std::string& text, const std::string& results_csv) {
  if (text.find('\0') != std::string::npos) throw InputError(Origin{results_csv, 0, 0}, "", "holds a NUL byte");
  CheckUtf8(text, results_csv);
  std::size_t pos = 0;
  int line = 1;
  auto record = [&]() {
    const std::size_t from = pos;
    std::vector<std::string> r = CsvRecord(text, &pos);
    line += static_cast<int>(std::count(text.begin() + static_cast<long>(from), text.begin() + static_cast<long>(pos), '\n'));
    return r;
  };
  const std::vector<std::string> head = record();
  if (head.empty() || head.front() != "run_id") throw InputError(Origin{results_csv, 1, 1}, "", "the first column is not run_id");
  SweepTable t;
  t.columns.assign(head.begin() + 1, head.end());
  for (const std::string& c : t.columns) {
    if (c == "status") break;   // the metrics begin here
    t.parameters.push_back(c);
  }
  std::set<std::string> ids;
  while (pos < text.size()) {
    const int row_line = line;
    std::vector<std::string> row = record();
    if (row.size() != head.size())
      throw InputError(Origin{results_csv, row_line, 0}, "",
                       "a row of " + std::to_string(row.size()) + " fields, the header has " + std::to_string(head.size()));
    const std::string& id = row.front();
    if (!IsRunId(id)) throw InputError(Origin{results_csv, row_line, 1}, "run_id", "'" + ShowValue(id, 60) + "' is not run_<number>");
    if (!ids.insert(id).second) throw InputError(Origin{results_csv, row_line, 1}, "run_id", id + " appears twice");
    t.ids.push_back(id);
    t.lines.push_back(row_line);
    t.cells.emplace_back(row.begin() + 1, row.end());
  }
  return t;
}

SweepTable ReadSweepTable(const std::filesystem::path& sweep_dir) {
  const std::string results_csv = (sweep_dir / "results.csv").string();
  SweepTable t = ParseSweepTable(ReadInputFile(results_csv, "a sweep's results.csv", kMaxTableBytes), results_csv);
  t.name = std::filesystem::absolute(sweep_dir).lexically_normal().filename().string();
  std::error_code ec;
  if (std::filesystem::exists(sweep_dir / "plan.json", ec)) {
    const SweepPlan plan = ReadPlan(sweep_dir / "plan.json");
    t.name = plan.name;
    t.scenario = plan.scenario;
    t.fixed = plan.fixed;
  }
  return t;
}

std::string SweepIndexPage(const SweepTable& table, const std::vector<std::string>& replay_links) {
  Json data;
  data["name"] = table.name;
  data["scenario"] = table.scenario;
  data["set"] = table.fixed;
  data["columns"] = table.columns;
  data["parameters"] = table.parameters;
  Json rows = Json::array();
  for (std::size_t i = 0; i < table.ids.size(); ++i)
    rows.push_back({{"id", table.ids[i]}, {"cells", table.cells[i]}, {"replay", replay_links[i]}});
  data["rows"] = rows;
  return FillTemplate("viewer/sweep_index.html", {{"TITLE", HtmlEscape(table.name)}, {"DATA", ScriptSafe(data.dump(-1, ' ', false, Json::error_handler_t::replace))}});
}

}  // namespace tethersim
