// Building concord::rbd models from URDF: the robots' facts (masses, sizes, joint order, frames),
// subset models, and the errors a user can cause (each must name the file, joint, frame or value).

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/rbd/algorithms.hpp"
#include "common/rbd/model.hpp"

namespace concord::rbd {
namespace {

const std::string kAliengo = CONCORD_MODELS_DIR "/aliengo.urdf";
const std::string kAliengoZ1 = CONCORD_MODELS_DIR "/aliengo_z1.urdf";

const std::vector<std::string> kLegJoints = {"FL_hip_joint", "FL_thigh_joint", "FL_calf_joint",
                                             "FR_hip_joint", "FR_thigh_joint", "FR_calf_joint",
                                             "RL_hip_joint", "RL_thigh_joint", "RL_calf_joint",
                                             "RR_hip_joint", "RR_thigh_joint", "RR_calf_joint"};
const std::vector<std::string> kArmJoints = {"arm_joint1", "arm_joint2", "arm_joint3",
                                             "arm_joint4", "arm_joint5", "arm_joint6"};
const std::vector<std::string> kFeet = {"FL_foot", "FR_foot", "RL_foot", "RR_foot"};

/// The message of the exception of type E that f throws; a test failure if it throws none or
/// another type.
template <typename E, typename F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw another exception type: " << e.what();
    return "";
  }
  ADD_FAILURE() << "did not throw";
  return "";
}

::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "message \"" << text << "\" does not contain \"" << part << "\"";
}

/// A file in the test's temporary directory, removed at the end of the scope.
class TempFile {
 public:
  TempFile(const std::string& name, const std::string& text)
      : path_((std::filesystem::path(::testing::TempDir()) /
               ("concord_rbd_" + std::to_string(::getpid()) + "_" + name))
                  .string()) {
    std::ofstream(path_) << text;
  }
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// A small valid URDF: a base link and one joint of the given type to a child link.
std::string two_link_urdf(const std::string& joint_type, const std::string& joint_name) {
  return R"(<?xml version="1.0"?>
<robot name="two_links">
  <link name="base">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name=")" +
         joint_name + R"(" type=")" + joint_type + R"(">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="5"/>
  </joint>
  <link name="arm">
    <inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
</robot>
)";
}

TEST(RbdModel, AliengoFacts) {
  const Model model = build_model(kAliengo);
  EXPECT_NEAR(model.total_mass(), 24.937, 1e-9);
  EXPECT_EQ(model.nq, 19);
  EXPECT_EQ(model.nv, 18);
  EXPECT_EQ(model.num_joints(), 12);
  EXPECT_EQ(model.joint_names(), kLegJoints);
  EXPECT_EQ(model.bodies[0].name, "trunk");
  for (const auto& foot : kFeet) {
    ASSERT_TRUE(model.has_frame(foot)) << foot;
    const std::string leg = foot.substr(0, 2);
    EXPECT_EQ(model.frames[model.frame_id(foot)].body, model.body_of_joint(leg + "_calf_joint"))
        << foot;
  }
  EXPECT_FALSE(model.has_frame("ee"));
}

TEST(RbdModel, AliengoZ1Facts) {
  const Model model = build_model(kAliengoZ1);
  EXPECT_NEAR(model.total_mass(), 29.355719, 1e-9);
  EXPECT_EQ(model.nq, 25);
  EXPECT_EQ(model.nv, 24);
  std::vector<std::string> expected = kLegJoints;
  expected.insert(expected.end(), kArmJoints.begin(), kArmJoints.end());
  EXPECT_EQ(model.joint_names(), expected);
  for (const auto& foot : kFeet) EXPECT_TRUE(model.has_frame(foot)) << foot;
  ASSERT_TRUE(model.has_frame("ee"));
  EXPECT_EQ(model.frames[model.frame_id("ee")].body, model.body_of_joint("arm_joint6"));
  // The arm adds exactly its own mass (facts: z1_arm.yaml total 4.418719 kg).
  EXPECT_NEAR(model.total_mass() - build_model(kAliengo).total_mass(), 4.418719, 1e-9);
}

TEST(RbdModel, RequiredFramesOfTheRealRobotsExist) {
  ModelOptions options;
  options.required_frames = kFeet;
  EXPECT_NO_THROW(build_model(kAliengo, options));
  options.required_frames.push_back("ee");
  EXPECT_NO_THROW(build_model(kAliengoZ1, options));
  const std::string msg = message_of<std::runtime_error>([&] { build_model(kAliengo, options); });
  EXPECT_TRUE(contains(msg, "'ee'"));
}

TEST(RbdModel, FrontHalfSubset) {
  const Model full = build_model(kAliengo);
  ModelOptions options;
  options.joints = {"FL_hip_joint", "FL_thigh_joint", "FL_calf_joint",
                    "FR_hip_joint", "FR_thigh_joint", "FR_calf_joint"};
  options.base_inertia_share = 0.5;
  const Model front = build_model(kAliengo, options);
  EXPECT_EQ(front.nq, 13);
  EXPECT_EQ(front.nv, 12);
  EXPECT_EQ(front.joint_names(), options.joints);
  EXPECT_NEAR(front.bodies[0].mass, 0.5 * full.bodies[0].mass, 1e-12);
  EXPECT_TRUE(front.bodies[0].com.isApprox(full.bodies[0].com, 1e-12));
  EXPECT_TRUE(front.bodies[0].inertia.isApprox(0.5 * full.bodies[0].inertia, 1e-12));
  EXPECT_TRUE(front.has_frame("FL_foot"));
  EXPECT_TRUE(front.has_frame("FR_foot"));
  EXPECT_FALSE(front.has_frame("RL_foot"));
  EXPECT_FALSE(front.has_frame("RR_foot"));
  // The kept legs are the full model's legs.
  for (const auto& name : options.joints) {
    const Body& a = front.bodies[front.body_of_joint(name)];
    const Body& b = full.bodies[full.body_of_joint(name)];
    EXPECT_EQ(a.mass, b.mass) << name;
    EXPECT_EQ(a.parent_p, b.parent_p) << name;
  }
}

TEST(RbdModel, SubsetWithUnknownJointThrowsNamingIt) {
  ModelOptions options;
  options.joints = {"FL_hip_joint", "FL_thigh_joint", "FL_knee_joint"};
  const std::string msg = message_of<std::runtime_error>([&] { build_model(kAliengo, options); });
  EXPECT_TRUE(contains(msg, "FL_knee_joint"));
}

TEST(RbdModel, SubsetWithoutAncestorJointThrowsNamingIt) {
  ModelOptions options;
  options.joints = {"FL_calf_joint"};  // its hip and thigh are dropped, so it is unreachable
  const std::string msg = message_of<std::runtime_error>([&] { build_model(kAliengo, options); });
  EXPECT_TRUE(contains(msg, "FL_calf_joint"));
}

TEST(RbdModel, MissingFileThrowsWithThePath) {
  const std::string path = "/nonexistent/concord/robot.urdf";
  const std::string msg = message_of<std::runtime_error>([&] { build_model(path); });
  EXPECT_TRUE(contains(msg, path));
}

TEST(RbdModel, MalformedUrdfThrowsNamingTheFile) {
  const TempFile file("malformed.urdf",
                      "<?xml version=\"1.0\"?>\n<robot name=\"broken\">\n"
                      "  <link name=\"base\">\n    <inertial>\n</robot>\n");
  const std::string msg = message_of<std::runtime_error>([&] { build_model(file.path()); });
  EXPECT_TRUE(contains(msg, file.path()));
}

TEST(RbdModel, MissingRequiredFrameThrowsNamingIt) {
  const TempFile file("no_feet.urdf", two_link_urdf("revolute", "arm_joint"));
  EXPECT_EQ(build_model(file.path()).nv, 7);  // the file itself is valid
  ModelOptions options;
  options.required_frames = {"FL_foot"};
  const std::string msg =
      message_of<std::runtime_error>([&] { build_model(file.path(), options); });
  EXPECT_TRUE(contains(msg, "FL_foot"));
  EXPECT_TRUE(contains(msg, file.path()));
}

TEST(RbdModel, PrismaticJointIsRejectedNamingIt) {
  const TempFile file("prismatic.urdf", two_link_urdf("prismatic", "slider_joint"));
  const std::string msg = message_of<std::runtime_error>([&] { build_model(file.path()); });
  EXPECT_TRUE(contains(msg, "slider_joint"));
  EXPECT_TRUE(contains(msg, file.path()));
}

TEST(RbdModel, NonUnitQuaternionThrowsWithTheValue) {
  const Model model = build_model(kAliengo);
  Data data(model);
  VectorX q = model.neutral();
  EXPECT_NO_THROW(forward_kinematics(model, data, q));
  q.segment<4>(3) << 0.9, 0.1, 0.2, 0.3;  // norm 0.9695...
  const std::string msg =
      message_of<std::invalid_argument>([&] { forward_kinematics(model, data, q); });
  EXPECT_TRUE(contains(msg, "0.9, 0.1, 0.2, 0.3"));
}

}  // namespace
}  // namespace concord::rbd
