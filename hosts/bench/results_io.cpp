#include "results_io.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "bench_plots.hpp"
#include "bench_summary.hpp"
#include "ompl_log.hpp"
#include "summary_markdown.hpp"
#include "tp/io/atomic_file.hpp"

namespace tp::bench {

namespace fs = std::filesystem;
using nlohmann::json;

nlohmann::json writeResults(const fs::path& dir, const BenchMeta& meta, const RunInfo& run,
                            std::vector<TrialRow> rows) {
  std::sort(rows.begin(), rows.end(),
            [](const TrialRow& a, const TrialRow& b) { return a.trial < b.trial; });
  // Each file is written whole to a temporary name and renamed, and a failed write (a full
  // disk) throws: no reader ever sees half a trials.csv or summary.json (SPEC §8).
  std::string csv = csvHeader(), jsonl;
  for (const TrialRow& r : rows) csv += csvLine(r);
  for (const TrialRow& r : rows) jsonl += toJson(r).dump() + "\n";
  writeFileAtomically(dir / "trials.csv", csv);
  writeFileAtomically(dir / "trials.jsonl", jsonl);
  const json summary = benchSummary(meta, run, rows);
  writeFileAtomically(dir / "summary.json", summary.dump(2) + "\n");
  writeFileAtomically(dir / "summary.md", summaryMarkdown(summary));
  std::ostringstream ompl;
  writeOmplLog(ompl, meta, run, rows);
  writeFileAtomically(dir / "ompl.log", ompl.str());
  writeBenchPlots(dir, summary, rows);
  return summary;
}

namespace {

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  if (!in)
    throw InputError(file.string() +
                     ": cannot open the file (not a bench results "
                     "directory? `tplan bench` writes it)");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

json parseJson(const std::string& text, const fs::path& file, std::size_t line) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    throw InputError(file.string() + (line ? ":" + std::to_string(line) : "") +
                     ": not valid JSON: " + e.what());
  }
}

std::vector<json> readLines(const fs::path& file) {
  std::istringstream in(readText(file));
  std::vector<json> out;
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);)
    if (++n, !line.empty()) out.push_back(parseJson(line, file, n));
  return out;
}

json withoutMeasured(json row) {
  for (const std::string& f : measuredRowFields()) row.erase(f);
  return row;
}

// trials.csv without its measured columns.
std::vector<std::string> csvWithoutMeasured(const fs::path& file) {
  std::istringstream in(readText(file));
  std::vector<std::string> lines;
  std::vector<bool> keep;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      if (c == ',' && !quoted) {
        cells.push_back(cell);
        cell.clear();
      } else {
        cell += c;
      }
    }
    cells.push_back(cell);
    if (keep.empty())
      for (const std::string& name : cells)
        keep.push_back(std::find(measuredRowFields().begin(), measuredRowFields().end(), name) ==
                       measuredRowFields().end());
    std::string kept;
    for (std::size_t i = 0; i < cells.size(); ++i)
      if (i >= keep.size() || keep[i]) kept += cells[i] + ",";
    lines.push_back(kept);
  }
  return lines;
}

}  // namespace

Results readResults(const fs::path& dir) {
  Results r;
  r.dir = dir;
  const fs::path file = dir / "summary.json";
  const json s = parseJson(readText(file), file, 0);
  if (s.value("format", "") != "terrainplanner-bench")
    throw InputError(file.string() + ": not a bench summary (format '" + s.value("format", "") +
                     "', expected 'terrainplanner-bench')");
  try {
    r.meta = metaFromJson(s);
    r.run = runFromJson(s.at("run"));
  } catch (const json::exception& e) {
    throw InputError(file.string() + ": incomplete bench summary: " + e.what());
  }
  const fs::path rows = dir / "trials.jsonl";
  std::size_t n = 0;
  for (const json& j : readLines(rows)) {
    ++n;
    try {
      r.rows.push_back(rowFromJson(j));
    } catch (const json::exception& e) {
      throw InputError(rows.string() + ":" + std::to_string(n) + ": not a trial row: " + e.what());
    }
  }
  return r;
}

std::vector<std::string> compareResults(const fs::path& a, const fs::path& b) {
  std::vector<std::string> diffs;
  const auto& run = runSpecificSummaryFields();
  const json sa = withoutRunSpecific(parseJson(readText(a / "summary.json"), a, 0), run);
  const json sb = withoutRunSpecific(parseJson(readText(b / "summary.json"), b, 0), run);
  for (const json& d : json::diff(sa, sb))
    diffs.push_back("summary.json " + d["op"].get<std::string>() + " " +
                    d["path"].get<std::string>() +
                    (d.contains("value") ? " = " + d["value"].dump() : ""));
  const auto ra = readLines(a / "trials.jsonl"), rb = readLines(b / "trials.jsonl");
  if (ra.size() != rb.size())
    diffs.push_back("trials.jsonl: " + std::to_string(ra.size()) + " rows against " +
                    std::to_string(rb.size()));
  for (std::size_t i = 0; i < std::min(ra.size(), rb.size()); ++i)
    if (withoutMeasured(ra[i]) != withoutMeasured(rb[i]))
      diffs.push_back("trials.jsonl line " + std::to_string(i + 1) + ": " +
                      withoutMeasured(ra[i]).dump() + " against " + withoutMeasured(rb[i]).dump());
  const auto ca = csvWithoutMeasured(a / "trials.csv"), cb = csvWithoutMeasured(b / "trials.csv");
  for (std::size_t i = 0; i < std::max(ca.size(), cb.size()); ++i)
    if (i >= ca.size() || i >= cb.size() || ca[i] != cb[i])
      diffs.push_back("trials.csv line " + std::to_string(i + 1) + " differs");
  return diffs;
}

}  // namespace tp::bench
