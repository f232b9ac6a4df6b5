#pragma once
// A strict pass over an OBJ file before tinyobjloader reads it. tinyobjloader is lenient by
// design: it reads "1 abc 0" as (1, 0, 0), "nan" as 0, skips unknown lines and only warns
// about face indices out of range (which would index past the arrays). texbench refuses such
// files instead, naming the line.
#include <string>

namespace texbench {

struct ObjStatistics {
  long positions = 0;
  long texcoords = 0;
  long normals = 0;
  long faces = 0;
};

// Throws UsageError "<path>:<line>: <problem>" at the first problem: an unknown statement, a
// number that does not parse, a NaN or infinite coordinate, a face with fewer than three
// corners, a zero or out-of-range index, a file with no faces.
ObjStatistics validateObj(const std::string& path, const std::string& text);

}  // namespace texbench
