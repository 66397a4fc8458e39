#include "tests/support/mujoco_test.h"

#include <mujoco/mujoco.h>

namespace seeksim::testing {
namespace {

void FailOnMujocoMessage(const char* message) {
  ADD_FAILURE() << "MuJoCo reported: " << message;
}

}  // namespace

void MujocoTest::SetUp() {
  mju_user_warning = FailOnMujocoMessage;
  mju_user_error = FailOnMujocoMessage;
}

void MujocoTest::TearDown() {
  mju_user_warning = nullptr;
  mju_user_error = nullptr;
}

std::string SceneXml(const std::string& body) {
  return R"(<mujoco>
  <visual><global offwidth="1280" offheight="960"/><map znear="0.01" zfar="50"/>
          <quality offsamples="0"/></visual>
  <statistic extent="2" center="0 0 0"/>
  <worldbody>
    <light pos="0 0 4" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="5 5 0.1" rgba="0.6 0.6 0.6 1"/>
)" + body + R"(
  </worldbody>
</mujoco>)";
}

std::string ScenePath(const std::string& name) {
  return std::string(SEEKSIM_MODELS_DIR) + "/scenes/" + name + ".xml";
}

}  // namespace seeksim::testing
