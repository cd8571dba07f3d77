// The caselist format (src/core/scene/caselist.h): read back what it writes, every malformed
// line refused with its line number.
#include <gtest/gtest.h>

#include "src/core/scene/caselist.h"
#include "src/core/util/error.h"

namespace shadelab {
namespace {

TEST(Caselist, ParsesCasesVersionAndComments) {
  const std::string text =
      "# a comment\n"
      "\n"
      "   # shadelab-corpus-version: 3\n"
      "light.spot.exp20  cases/light.spot.exp20.gltf\t128x64 gouraud\n"
      "tri.flat /abs/scene.glb 64x64 flat   \n";
  const Caselist list = parseCaselist(text, "corpus/caselist.txt");
  EXPECT_EQ(list.corpusVersion, "3");
  ASSERT_EQ(list.cases.size(), 2u);
  EXPECT_EQ(list.cases[0].name, "light.spot.exp20");
  EXPECT_EQ(list.cases[0].scenePath, "corpus/cases/light.spot.exp20.gltf");
  EXPECT_EQ(list.cases[0].width, 128);
  EXPECT_EQ(list.cases[0].height, 64);
  EXPECT_EQ(list.cases[0].method, "gouraud");
  EXPECT_EQ(list.cases[0].line, 4);
  EXPECT_EQ(list.cases[1].scenePath, "/abs/scene.glb");  // absolute paths are kept
  EXPECT_EQ(list.cases[1].method, "flat");
}

TEST(Caselist, FormatReadsBack) {
  std::vector<SuiteCase> cases(2);
  cases[0] = {"a.b", "cases/a.b.gltf", "", 64, 32, "flat", 0};
  cases[1] = {"c-d_e", "cases/c.gltf", "", 256, 256, "gouraud", 0};
  const std::string text = formatCaselist(cases, "7");
  const Caselist back = parseCaselist(text, "caselist.txt");
  EXPECT_EQ(back.corpusVersion, "7");
  ASSERT_EQ(back.cases.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.cases[i].name, cases[i].name);
    EXPECT_EQ(back.cases[i].scene, cases[i].scene);
    EXPECT_EQ(back.cases[i].scenePath, cases[i].scene);  // no folder: relative to the working folder
    EXPECT_EQ(back.cases[i].width, cases[i].width);
    EXPECT_EQ(back.cases[i].height, cases[i].height);
    EXPECT_EQ(back.cases[i].method, cases[i].method);
    EXPECT_EQ(caselistLine(back.cases[i]), caselistLine(cases[i]));
  }
}

// Each bad line is refused with the line it is on and what is wrong with it.
TEST(Caselist, RefusesMalformedLines) {
  struct Bad {
    const char* text;
    const char* mentions;
  };
  const Bad bad[] = {
      {"ok s.gltf 8x8 flat\nonly three fields\n", "found 3"},
      {"ok s.gltf 8x8 flat extra\n", "found 5"},
      {"bad/name s.gltf 8x8 flat\n", "may hold only"},
      {"a s.gltf 8x8 flat\na t.gltf 8x8 flat\n", "listed twice"},
      {"a s.gltf 8 flat\n", "WIDTHxHEIGHT"},
      {"a s.gltf 0x8 flat\n", "WIDTHxHEIGHT"},
      {"a s.gltf 8x16385 flat\n", "WIDTHxHEIGHT"},
      {"a s.gltf 8x-1 flat\n", "WIDTHxHEIGHT"},
      {"a s.gltf 99999999999x8 flat\n", "WIDTHxHEIGHT"},
      {"a s.gltf 8x8 phong\n", "'flat' or 'gouraud'"},
      {"# shadelab-corpus-version: 1\n# shadelab-corpus-version: 2\n", "second corpus version"},
      {"# shadelab-corpus-version:\n", "one word"},
  };
  for (const Bad& b : bad) {
    try {
      parseCaselist(b.text, "list.txt");
      ADD_FAILURE() << "accepted: " << b.text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "list.txt");
      EXPECT_EQ(e.where().rfind("line ", 0), 0u) << e.where();
      EXPECT_NE(e.problem().find(b.mentions), std::string::npos) << e.problem();
    }
  }
  // The line number is the offending line's.
  try {
    parseCaselist("a s.gltf 8x8 flat\n\n# c\nb s.gltf 8x8 smooth\n", "list.txt");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "line 4");
  }
}

TEST(Caselist, MissingFileIsAnInputError) {
  EXPECT_THROW(readCaselist("/nonexistent/caselist.txt"), InputError);
}

}  // namespace
}  // namespace shadelab
