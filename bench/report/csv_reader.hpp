#pragma once
// Reads back the CSV texbench writes (RFC 4180: quoted fields may hold commas, quotes and line
// breaks). Used by `texbench merge`, the multi-process runner and the gate, so every error names
// the file and the line.
#include <charconv>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "core/errors.hpp"

namespace texbench {

struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each as long as the header
  std::vector<int> lines;                      // each row's first line in the file (1-based)

  // The index of a column. Throws UsageError naming the file when it is absent.
  std::size_t column(const std::string& name) const;
  bool has(const std::string& name) const;
};

// Throws UsageError for a missing or unreadable file (core/input_file.hpp: regular files only,
// bounded), an empty one (no header), an unterminated quote, a last row without its line end
// (a file cut short), or a row whose field count differs from the header's.
CsvTable readCsv(const std::string& path);
CsvTable parseCsv(const std::string& text, const std::string& path);

// The same checks, one row at a time, for files of 10^5 rows and more (a frontier's run): a
// table of every row as strings was most of `texbench frontier`'s memory (issue 47). `on_header`
// sees the table with no rows; `on_row` sees it holding exactly one row (rows[0], lines[0]), so
// CsvRow(t, 0) reads it; the row is gone once it returns.
void forEachCsvRow(const std::string& text, const std::string& path, const std::function<void(const CsvTable&)>& on_header,
                   const std::function<void(CsvTable&)>& on_row);

// One row's typed fields, each error naming file, line and column (every reader of texbench's
// CSV files: results, estimates, frontiers).
class CsvRow {
 public:
  CsvRow(const CsvTable& t, std::size_t r) : t_(t), r_(r) {}
  const std::string& text(const std::string& col) const { return t_.rows[r_][t_.column(col)]; }
  bool has(const std::string& col) const { return t_.has(col); }
  double number(const std::string& col, double if_empty = 0) const { return parse(col, text(col), if_empty); }
  // A frame time: positive and under an hour (a config is killed long before), or the gate
  // would take -1, 0 or 1e308 ms for a measurement. `optional` allows an empty cell (if_empty).
  // A measured time is at least 1e-6 ms, the resolution samples.csv is written at (%.6f): one
  // below it would be written back as 0 by merge, which every reader then refuses.
  double frameTime(const std::string& col, bool optional) const {
    if (optional && text(col).empty()) return -1;
    const double v = number(col);
    if (text(col).empty() || !(v >= 0) || v > 3.6e6 || (!optional && v < 1e-6))
      fail(col, text(col), optional ? "not a frame time (0 to 3.6e6 ms)" : "not a frame time (1e-6 to 3.6e6 ms)");
    return v;
  }
  // A whole number in lo..hi: a count or size texbench writes is never negative (-1 only
  // where it means "none": `lo` -1), and one beyond an int (or 2^53 for the big counts) is no
  // longer what was written, so it is refused rather than wrapped.
  long integer(const std::string& col, long if_empty = 0, long lo = 0, long hi = kIntMax) const {
    const double v = number(col, static_cast<double>(if_empty));
    if (v != std::floor(v)) fail(col, text(col), "not an integer");
    if (v < static_cast<double>(lo) || v > static_cast<double>(hi))
      fail(col, text(col), ("not an integer in " + std::to_string(lo) + ".." + std::to_string(hi)).c_str());
    return static_cast<long>(v);
  }
  // A number in lo..hi (a PSNR, an SSIM, a view, a share of cores): what it can be, or the
  // file is named, since a damaged cell would otherwise outweigh every real row (issue 47).
  double within(const std::string& col, double lo, double hi, const std::string& what, double if_empty = 0) const {
    const double v = number(col, if_empty);
    if (!text(col).empty() && !(v >= lo && v <= hi)) fail(col, text(col), what.c_str());
    return v;
  }
  [[noreturn]] void refuse(const std::string& col, const char* what) const { fail(col, text(col), what); }
  // The row's `technique` is the one its config `name` begins with (config_spec.cpp writes a
  // name as "technique:field=value:..."): results.csv, estimate.csv and frontier.csv alike.
  void requireTechniqueOfName() const {
    const std::string& name = text("name");
    if (name.substr(0, name.find(':')) != text("technique"))
      refuse("technique", ("not the technique config '" + name + "' names").c_str());
  }
  static constexpr long kIntMax = 2147483647;
  static constexpr long kCountMax = 9007199254740992;  // 2^53: exact in a double

 private:
  const CsvTable& t_;
  std::size_t r_;

  [[noreturn]] void fail(const std::string& col, const std::string& v, const char* what) const {
    // A value quoted in part: a 5 MB cell is not a readable message.
    throw UsageError(t_.path + ":" + std::to_string(t_.lines[r_]) + ": column '" + col + "' holds " + quoteValue(v) +
                     ", " + what);
  }
  double parse(const std::string& col, const std::string& v, double if_empty) const {
    if (v.empty()) return if_empty;
    double out = 0;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
    if (ec != std::errc() || end != v.data() + v.size() || !std::isfinite(out)) fail(col, v, "not a number");
    return out;
  }
};

}  // namespace texbench
