#pragma once
// Raw SQL on an SQLite file, as another program (or a hand) would write it: the history tests'
// damage is made this way, never through texbench's own writer.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <string>

namespace texbench::testing {

inline void rawSql(const std::string& path, const std::string& text) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  char* err = nullptr;
  const int rc = sqlite3_exec(db, text.c_str(), nullptr, nullptr, &err);
  const std::string message = err ? err : "";
  sqlite3_free(err);
  sqlite3_close(db);
  ASSERT_EQ(rc, SQLITE_OK) << message;
}

}  // namespace texbench::testing
