// The object catalogue: every top-level body of every shipped scene is a catalogued object or a
// robot, every scale the drawer cabinet is drawn at is an object of its own, and a malformed
// catalogue is refused naming the entry.

#include "scenarios/datasets/object_catalogue.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "scenarios/datasets/bop_annotation.h"
#include "scenarios/setup/target_dataset.h"
#include "sim/check.h"
#include "sim/rigid_links.h"
#include "tests/support/mujoco_test.h"

namespace seeksim::scenarios {
namespace {

using ::testing::HasSubstr;

TEST(ObjectCatalogueTest, EveryShippedSceneIsCataloguedWithStableIds) {
  const ObjectCatalogue& c = ObjectCatalogue::Default();
  ASSERT_NE(c.Find("green_box", 1.0), nullptr);
  EXPECT_EQ(c.Find("green_box", 1.0)->id, 1);  // ids are never renumbered
  EXPECT_EQ(c.Find("hand_index", 1.0)->id, 31);
  for (double s : DrawerCabinetScales()) EXPECT_NE(c.Find("drawer_cabinet", s), nullptr) << s;
  EXPECT_EQ(c.Find("drawer_cabinet", 0.93), nullptr);
  EXPECT_EQ(c.Find("drawer_cabinet", 1.05)->name(), "drawer_cabinet@1.05");
  for (const char* scene : {"st12_green_box", "st12_empty", "baxter_drawer", "baxter_pointing"}) {
    const sim::World world = sim::World::FromFile(testing::ScenePath(scene));
    const BopAnnotator annotator(world, c, scene);  // throws on a body that is neither catalogued nor a robot
    EXPECT_FALSE(annotator.models().empty()) << scene;
    for (const BopModel& m : annotator.models()) {
      EXPECT_GT(m.mesh.faces.size(), 10u) << m.entry.name();
      EXPECT_EQ(m.mesh.vertices.size(), m.mesh.normals.size());
    }
  }
  // The pointing forearm is three rigid parts: forearm, hand, index finger.
  const sim::World pointing = sim::World::FromFile(testing::ScenePath("baxter_pointing"));
  int hand_links = 0;
  for (const sim::RigidLink& l : sim::RigidLinks(pointing)) hand_links += l.root == pointing.body_id("hand_arm");
  EXPECT_EQ(hand_links, 3);
}

TEST(ObjectCatalogueTest, RefusesAMalformedCatalogueNamingTheEntry) {
  const std::string path = ::testing::TempDir() + "/catalogue_test.yaml";
  auto error_of = [&](const std::string& text) {
    std::ofstream(path) << text;
    try {
      ObjectCatalogue::Load(path);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error_of("robots: [r]\nobjects:\n  - {id: 1, body: a}\n  - {id: 1, body: b}\n"), HasSubstr("objects[1]: id 1 is given twice"));
  EXPECT_THAT(error_of("robots: [r]\nobjects:\n  - {id: 1, body: a}\n  - {id: 2, body: a, scale: 1.0}\n"), HasSubstr("a at scale 1 is given twice"));
  EXPECT_THAT(error_of("robots: [r]\nobjects:\n  - {id: 0, body: a}\n"), HasSubstr("objects[0]"));
  EXPECT_THAT(error_of("robots: [r]\nobjects:\n  - {id: 1, body: a, colour: red}\n"), HasSubstr("colour"));
  EXPECT_THAT(error_of("robots: [a]\nobjects:\n  - {id: 1, body: a}\n"), HasSubstr("is listed as a robot"));
}

// A scene with a body the catalogue lacks is refused, naming the body.
TEST(ObjectCatalogueTest, AnUncataloguedBodyIsAnError) {
  const sim::World world = sim::World::FromString(testing::SceneXml(R"(<body name="stranger"><geom type="box" size="0.1 0.1 0.1"/></body>)"));
  try {
    BopAnnotator(world, ObjectCatalogue::Default(), "test scene");
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("body 'stranger'"));
  }
}

}  // namespace
}  // namespace seeksim::scenarios
