#pragma once
// meta.json's fields checked once, as readRun reads it: each key texbench writes and a reader
// takes (compare's like-with-like keys, merge's shard keys, the matrix's labels, the totals) is
// of the type and range texbench writes, or the whole run is refused naming the key. A reader
// that met `"width": "64"` used to take its dump, `"64"`, as the width and went on (issue 28).
// Keys texbench does not know are left alone: a newer texbench may add some.
#include <string>

#include <nlohmann/json.hpp>

namespace texbench {

// Throws UsageError: "PATH: "KEY" holds VALUE, not WHAT".
void checkRunMeta(const nlohmann::ordered_json& meta, const std::string& path);

}  // namespace texbench
