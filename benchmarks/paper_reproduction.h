// What every paper reproduction of `ocplab reproduce` returns, and the common ways of
// showing it: one row per published value, the paper's value beside ours with the relative
// difference (ours - paper) / paper, the verification error of the solution the value comes
// from (NaN where the value is not the output of a trajectory), and a note where we differ
// by more than a few percent and know why.
#pragma once

#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

namespace ocplab::bench {

/// `paper` and `rel_diff` of a row whose quantity the paper states no value for (printed "-",
/// null in JSON, left out of the summary's count of published values).
inline constexpr double kNoPaperValue = std::numeric_limits<double>::quiet_NaN();

/// One published value beside ours.
struct ReproductionRow {
  std::string table;       ///< The paper's table or figure, e.g. "4" or "scenario-2".
  nlohmann::json case_of;  ///< Object: the case's parameters, e.g. {"altitude_km": 450}.
  std::string quantity;    ///< Name with unit suffix, e.g. "fuel_3y_kg".
  double paper = 0.0;
  double ours = 0.0;
  double rel_diff = 0.0;  ///< (ours - paper) / paper; see RelativeDifference.
  double verification_error = std::numeric_limits<double>::quiet_NaN();
  std::string note;
};

/// (ours - paper) / paper; ours - paper when the paper's value is zero.
double RelativeDifference(double ours, double paper);

/// A paper reproduced: the rows and anything the paper adds to its JSON object.
struct PaperReproduction {
  std::string paper;     ///< Command-line name, e.g. "leo-altitude".
  std::string citation;  ///< Authors, year, journal, the tables reproduced.
  std::vector<ReproductionRow> rows;
  /// Further members of the JSON object (for example the solved cases), merged into it.
  nlohmann::json details = nlohmann::json::object();
  /// Further text printed after the rows (comparisons the tables do not hold).
  std::string extra_text;
  double seconds = 0.0;
};

/// {"paper": ..., "rows": [{"table", "case", "quantity", "paper", "ours", "rel_diff",
/// "verification_error", "note"}], ...details, "seconds": s}. NaN is written as null.
nlohmann::json ToJson(const PaperReproduction& reproduction);

/// The rows grouped by table, then extra_text.
void PrintReproduction(const PaperReproduction& reproduction, std::ostream& out);

/// One line: published values (rows with a finite paper value), how many within 5 %, worst
/// verification error, time.
std::string SummaryLine(const PaperReproduction& reproduction);

/// Writes DIRECTORY/<stem>.csv and DIRECTORY/<stem>.md (case keys as columns).
void WriteRowTables(const PaperReproduction& reproduction, const std::string& directory,
                    const std::string& stem);

/// How a reproduction is run.
struct PaperRunOptions {
  /// Empty: compute only. Otherwise write the tables (WriteRowTables) and figures here.
  std::string out_directory;
  std::ostream* progress = nullptr;  ///< One line per solved case, when not null.
};

/// A reproduced paper: its command-line name and the function that reproduces it.
struct PaperEntry {
  std::string name;
  std::function<PaperReproduction(const PaperRunOptions&)> reproduce;
};

}  // namespace ocplab::bench
