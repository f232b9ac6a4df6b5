#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/errors.hpp"
#include "geometry/mesh_source.hpp"
#include "geometry/obj_import.hpp"
#include "support/scratch_dir.hpp"

namespace texbench {
namespace {

class ObjTest : public testing::ScratchDir {
 protected:
  static std::string error(const std::string& path) {
    try {
      importObj(path);
    } catch (const UsageError& e) {
      return e.what();
    }
    return "";
  }
};

constexpr const char* kTetrahedron =
    "# a tetrahedron without normals or texture coordinates\n"
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
    "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

}  // namespace

TEST_F(ObjTest, BunnyImportsWithItsKnownCounts) {
  ASSERT_TRUE(std::filesystem::exists(kBunnyPath)) << "glmark2-data missing: run scripts/setup";
  const MeshData m = importObj(std::string(kBunnyPath));
  EXPECT_EQ(m.vertices.size(), 34835u);  // every position used, no vt or vn to split them
  EXPECT_EQ(m.triangleCount(), 69666u);
  EXPECT_EQ(m.dropped_degenerate, 0);
  EXPECT_FALSE(m.has_uvs);
  const Bounds b = bounds(m);
  const glm::vec3 s = b.size();
  EXPECT_NEAR(std::max({s.x, s.y, s.z}), 2.0f, 1e-5f);
  EXPECT_NEAR(glm::length(b.centre()), 0.0f, 1e-5f);
  for (const Vertex& v : m.vertices) EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-4f);
  // As a run loads it: box mapping splits the vertices between faces.
  const LoadedMesh loaded = loadMesh(parseMeshSpec("bunny"));
  EXPECT_EQ(loaded.mapping, Mapping::box);
  EXPECT_GT(loaded.mesh.vertices.size(), 34835u);
  EXPECT_EQ(loaded.mesh.triangleCount(), 69666u);
}

TEST_F(ObjTest, MissingNormalsAreComputedOutward) {
  const MeshData m = importObj(write("tet.obj", kTetrahedron));
  ASSERT_EQ(m.triangleCount(), 4u);
  const glm::vec3 c = bounds(m).centre();
  for (const Vertex& v : m.vertices) {
    EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5f);
    EXPECT_GT(glm::dot(v.normal, v.position - c), 0.0f);
  }
}

TEST_F(ObjTest, GivenNormalsAndUvsAreKept) {
  const MeshData m = importObj(write("quad.obj",
                                     "v 0 0 0\nv 2 0 0\nv 2 2 0\nv 0 2 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                     "vn 0 0 3\nf 1/1/1 2/2/1 3/3/1 4/4/1\n"));
  EXPECT_TRUE(m.has_uvs);
  EXPECT_EQ(m.triangleCount(), 2u);                                         // the quad is triangulated
  for (const Vertex& v : m.vertices) EXPECT_NEAR(v.normal.z, 1.0f, 1e-6f);  // normalised
  EXPECT_EQ(defaultMapping(parseMeshSpec(write("q2.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")), true),
            Mapping::param);
}

TEST_F(ObjTest, DegenerateTrianglesAreDroppedAndCounted) {
  const MeshData m = importObj(write("degenerate.obj",
                                     "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\n"
                                     "f 1 2 3\n"     // fine
                                     "f 1 2 4\n"     // collinear: zero area
                                     "f 1 1 3\n"));  // repeated corner
  EXPECT_EQ(m.triangleCount(), 1u);
  EXPECT_EQ(m.dropped_degenerate, 2);
}

TEST_F(ObjTest, EveryMalformedFileNamesItsLine) {
  struct Case {
    std::string text;
    const char* expect;
  };
  const Case cases[] = {
      {"v 0 0 0\nv 1 abc 0\nv 0 1 0\nf 1 2 3\n", ":2: 'abc' is not a number"},
      {"v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", ":2: coordinate 'nan' is not finite"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nv inf 1 0\nf 1 2 3\n", ":4: coordinate 'inf' is not finite"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", ":4: vertex index 9 is out of range (3 defined so far)"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n", ":4: vertex index 0"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", ":4: a face needs at least three corners"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/5 2 3\n", ":4: texture coordinate index 5 is out of range"},
      {"hello world\nv 0 0 0\n", ":1: unknown statement 'hello'"},
      {"v 0 0\nv 1 0 0\n", ":1: 'v' takes 3 to 7 numbers; this line has 2"},
      // The count named is the line's, not the least the statement takes.
      {"v 0 0 0\nvt 0 0 0 0\n", ":2: 'vt' takes 1 to 3 numbers; this line has 4"},
      {"vn 0 0\n", ":1: 'vn' takes 3 numbers; this line has 2"},
      // A huge token is quoted in part, a NUL in it shown, so the message stays one short line.
      {"v 0 0 0\nv 1 " + std::string(5000000, '9') + "x 0\n", "... (5000001 characters) is not a number"},
      {std::string("v 0 0 0\nv 1 2\x00" "3 0\n", 16), "not an OBJ text file"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", ":4: 'x' is not an index"},
      // A slash with no index after it: tinyobjloader read the next corner's number as the
      // index, unbounded (an out-of-bounds read before the validator refused these).
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/ 3 2\n", ":5: face corner '1/' ends in '/' with no texture"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1// 3 2\n", ":5: face corner '1//' ends in '/' with no normal"},
      // Finite as a double, infinite as the float a mesh holds.
      {"v 0 0 0\nv 0 1e39 0\nv 0 1 0\nf 1 2 3\n", ":2: coordinate '1e39' is beyond single precision"},
      {"# only a comment\n", "has no faces"},
      {std::string("\x7f"
                   "ELF\x02\x01\x01\x00\x00",
                   9),
       "binary data"},
  };
  int n = 0;
  for (const Case& c : cases) {
    const std::string path = write("bad" + std::to_string(n++) + ".obj", c.text);
    const std::string what = error(path);
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(c.expect), std::string::npos) << "for\n" << c.text << "got: " << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_LT(what.size(), path.size() + 200) << "a message one can read: " << what.substr(0, 300);
  }
}

TEST_F(ObjTest, GoodCornerFormsStillImport) {
  // v, v/t, v/t/n and v//n are all OBJ; only the dangling slashes are refused.
  const std::string path = write("forms.obj",
                                 "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n"
                                 "f 1/1 2/2 3/3\nf 1//1 2//1 3//1\nf 1/1/1 2/2/1 3/3/1\nf 1 2 3\n");
  EXPECT_EQ(error(path), "");
}

TEST_F(ObjTest, AMeshTooSmallToScaleIsRefusedNotNaN) {
  // Side 1e-44: valid floats, but 2/side overflows single precision.
  const std::string path = write("tiny.obj", "v 0 0 0\nv 1e-44 0 0\nv 0 1e-44 0\nf 1 2 3\n");
  EXPECT_NE(error(path).find("beyond what single precision can scale"), std::string::npos) << error(path);
}

TEST_F(ObjTest, MissingFileDirectoryAndOversizedFileAreRefused) {
  EXPECT_NE(error((dir_ / "absent.obj").string()).find("does not exist"), std::string::npos);
  EXPECT_NE(error(dir_.string()).find("is not a regular file"), std::string::npos);
  const std::string path = write("tet.obj", kTetrahedron);
  try {
    importObj(path, MemoryBudget{16});
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("above the 16 B limit"), std::string::npos) << e.what();
  }
}

TEST_F(ObjTest, MeshSpecsParseNamesAndPaths) {
  EXPECT_EQ(parseMeshSpec("torus").name(), "torus");
  EXPECT_EQ(parseMeshSpec("bunny").name(), "bunny");
  EXPECT_EQ(parseMeshSpec("models/x.obj").name(), "models/x.obj");
  EXPECT_THROW(parseMeshSpec("teapot"), UsageError);
  MeshSpec bunny = parseMeshSpec("bunny");
  bunny.tess = 8;
  EXPECT_THROW(loadMesh(bunny), UsageError);  // a fixed model has no tessellation
}

}  // namespace texbench
