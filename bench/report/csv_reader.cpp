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

void forEachCsvRow(const std::string& text, const std::string& path, const std::function<void(const CsvTable&)>& on_header,
                   const std::function<void(CsvTable&)>& on_row) {
  CsvTable t;
  t.path = path;
  bool have_header = false;
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false, in_record = false;
  int line = 1, start = 1;
  const auto endRecord = [&] {
    fields.push_back(std::move(field));
    field.clear();
    // Judged as each row ends, so that a damaged file stops here rather than after all of it
    // is read: texbench writes no empty line and no row of another width.
    if (fields.size() == 1 && fields[0].empty())
      throw UsageError(path + ":" + std::to_string(start) + ": an empty line; texbench writes none (an edited file?)");
    if (have_header && fields.size() != t.header.size()) {
      throw UsageError(path + ":" + std::to_string(start) + ": " + std::to_string(fields.size()) +
                       " fields where the header has " + std::to_string(t.header.size()));
    }
    if (!have_header) {
      t.header = std::move(fields);
      have_header = true;
      on_header(t);
    } else {
      t.rows.assign(1, std::move(fields));
      t.lines.assign(1, start);
      on_row(t);
      t.rows.clear();
      t.lines.clear();
    }
    fields.clear();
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
  if (!have_header) throw UsageError(path + " is empty: no header line");
}

CsvTable parseCsv(const std::string& text, const std::string& path) {
  CsvTable whole;
  whole.path = path;
  forEachCsvRow(
      text, path, [&](const CsvTable& t) { whole.header = t.header; },
      [&](CsvTable& t) {
        whole.rows.push_back(std::move(t.rows.front()));
        whole.lines.push_back(t.lines.front());
      });
  return whole;
}

CsvTable readCsv(const std::string& path) {
  return parseCsv(readInputFile(path), path);
}

}  // namespace texbench
