#include "report/csv_reader.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "core/input_file.hpp"

namespace texbench {

std::size_t CsvTable::column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) throw UsageError(path + " has no '" + name + "' column; was it written by texbench?");
  return static_cast<std::size_t>(it - header.begin());
}

bool CsvTable::has(const std::string& name) const {
  return std::find(header.begin(), header.end(), name) != header.end();
}

CsvTable parseCsv(const std::string& text, const std::string& path) {
  CsvTable t;
  t.path = path;
  std::vector<std::vector<std::string>> records;
  std::vector<int> starts;
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false, in_record = false;
  int line = 1, start = 1;
  const auto endRecord = [&] {
    fields.push_back(std::move(field));
    field.clear();
    // Judged as each row ends, so that a damaged file stops here rather than after all of it
    // is held in memory: texbench writes no empty line and no row of another width.
    if (fields.size() == 1 && fields[0].empty())
      throw UsageError(path + ":" + std::to_string(start) + ": an empty line; texbench writes none (an edited file?)");
    if (!records.empty() && fields.size() != records.front().size()) {
      throw UsageError(path + ":" + std::to_string(start) + ": " + std::to_string(fields.size()) +
                       " fields where the header has " + std::to_string(records.front().size()));
    }
    records.push_back(std::move(fields));
    fields.clear();
    starts.push_back(start);
    in_record = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (!in_record) {
      in_record = true;
      start = line;
    }
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (c == '"' && field.empty()) {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(std::move(field));
      field.clear();
    } else if (c == '\n') {
      if (!field.empty() && field.back() == '\r') field.pop_back();
      endRecord();
      ++line;
    } else {
      field += c;
    }
  }
  if (quoted) throw UsageError(path + ":" + std::to_string(start) + ": a quoted field never ends (truncated file?)");
  // texbench ends every row with a newline: a file that stops inside a row was cut short (a
  // copy or a disk that failed), and its last field may have lost digits and still parse.
  if (in_record)
    throw UsageError(path + ":" + std::to_string(start) + ": the last row has no line end: the file was cut short");
  if (records.empty()) throw UsageError(path + " is empty: no header line");
  t.header = std::move(records.front());
  for (std::size_t r = 1; r < records.size(); ++r) {
    t.rows.push_back(std::move(records[r]));
    t.lines.push_back(starts[r]);
  }
  return t;
}

CsvTable readCsv(const std::string& path) {
  return parseCsv(readInputFile(path), path);
}

}  // namespace texbench
