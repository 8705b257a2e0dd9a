// The fuzz target's seeds: valid messages of every type, encoded, with the offsets of their
// counts found from the encoding itself (so that a field added to a type moves them without an
// edit here).

#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "concord/lcm/validate.hpp"
#include "decode_target.hpp"
#include "samples.hpp"

namespace concord::fuzz {
namespace {

template <class Msg>
std::vector<std::uint8_t> encode(const Msg& m) {
  const int n = m.getEncodedSize();
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(n));
  if (m.encode(bytes.data(), 0, n) != n)
    throw std::logic_error(std::string(Msg::getTypeName()) + ": a seed does not encode");
  return bytes;
}

std::size_t first_difference(const std::vector<std::uint8_t>& a,
                             const std::vector<std::uint8_t>& b) {
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  return i;
}

std::uint64_t big_endian(const std::vector<std::uint8_t>& bytes, std::size_t at, std::size_t n) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < n; ++i) v = (v << 8) | bytes.at(at + i);
  return v;
}

// The fields of Msg that the mutations aim at: its int32 counts and its strings.
template <class Msg>
struct Fields {
  std::vector<std::int32_t Msg::*> counts;
  std::vector<std::string Msg::*> strings;
  std::vector<std::vector<std::string> Msg::*> string_arrays;
};

// The offset of the integer field of m in its encoding: clearing the field's lowest non-zero byte
// changes that byte alone (everything before it encodes as before). For a count, the array it
// counts gets shorter, so encode() stays within the message's arrays.
template <class Msg, class Int>
std::size_t offset_of(const Msg& m, Int Msg::*field, const std::vector<std::uint8_t>& bytes) {
  using Unsigned = std::make_unsigned_t<Int>;
  const Unsigned value = static_cast<Unsigned>(m.*field);
  if (value == 0) throw std::logic_error(std::string(Msg::getTypeName()) + ": a zero field");
  std::size_t k = 0;  // the lowest non-zero byte, counted from the least significant one
  while (((value >> (8 * k)) & 0xff) == 0) ++k;
  Msg changed = m;
  changed.*field = static_cast<Int>(value & ~(static_cast<Unsigned>(0xff) << (8 * k)));
  const std::size_t at = first_difference(bytes, encode(changed)) - (sizeof(Int) - 1 - k);
  if (big_endian(bytes, at, sizeof(Int)) != static_cast<std::uint64_t>(value))
    throw std::logic_error(std::string(Msg::getTypeName()) + ": a field's offset not found");
  return at;
}

// The offset of a string's length prefix (string_of(msg) is the string; none for an empty one):
// emptying the string changes the prefix's last byte first (lengths under 256).
template <class Msg, class StringOf>
std::optional<std::size_t> length_offset(const Msg& m, const StringOf& string_of,
                                         const std::vector<std::uint8_t>& bytes) {
  Msg changed = m;
  const std::size_t length = string_of(changed).size() + 1;
  if (length == 1) return std::nullopt;
  if (length > 255)
    throw std::logic_error(std::string(Msg::getTypeName()) + ": a seed string of that length");
  string_of(changed).clear();
  const std::size_t at = first_difference(bytes, encode(changed)) - 3;
  if (big_endian(bytes, at, 4) != length)
    throw std::logic_error(std::string(Msg::getTypeName()) + ": a string's offset not found");
  return at;
}

// The seed of message m (its seq set to 1: the mutations' fresh seqs count on from 2).
template <class Msg, class... Sizes>
Seed seed(Msg m, const Fields<Msg>& fields, std::string what, Sizes... sizes) {
  m.seq = 1;
  if (auto error = lcmutil::find_error(m, sizes...))
    throw std::logic_error("an invalid seed (" + what + "): " + *error);
  Seed s;
  s.type = Msg::getTypeName();
  s.what = std::move(what);
  s.bytes = encode(m);
  s.seq_offset = offset_of(m, &Msg::seq, s.bytes);
  for (auto count : fields.counts) {
    if (m.*count != 0) s.counts.push_back(offset_of(m, count, s.bytes));
  }
  std::vector<std::function<std::string&(Msg&)>> strings;
  for (auto field : fields.strings) {
    strings.push_back([field](Msg& x) -> std::string& { return x.*field; });
  }
  for (auto field : fields.string_arrays) {
    for (std::size_t i = 0; i < (m.*field).size(); ++i)
      strings.push_back([field, i](Msg& x) -> std::string& { return (x.*field)[i]; });
  }
  for (const auto& string_of : strings) {
    if (auto at = length_offset(m, string_of, s.bytes)) s.counts.push_back(*at);
  }
  return s;
}

}  // namespace

std::vector<Seed> make_seeds() {
  using namespace concord;  // the message types
  std::mt19937_64 rng(20261217);
  std::vector<Seed> seeds;

  const Fields<robot_state_t> state{
      {&robot_state_t::num_joints, &robot_state_t::num_feet, &robot_state_t::num_floor_contacts},
      {},
      {&robot_state_t::floor_contacts}};
  const Fields<joint_command_t> command{{&joint_command_t::num_joints}, {}, {}};
  for (const int nj : {kQuadrupedJoints, kArmRobotJoints}) {
    robot_state_t s = test::random_robot_state(rng, nj, kFeet);
    s.num_floor_contacts = 2;  // counted, so that the mutations find the count
    s.floor_contacts = {"trunk", "FL_calf"};
    seeds.push_back(seed(s, state, std::to_string(nj) + " joints, 4 feet", nj, kFeet));
    joint_command_t c = test::random_joint_command(rng, nj);
    seeds.push_back(seed(c, command, std::to_string(nj) + " joints", nj));
    c.mode = joint_command_t::MODE_SAFE_STOP;
    seeds.push_back(seed(c, command, std::to_string(nj) + " joints, safe stop", nj));
  }

  const Fields<admm_iterate_t> iterate{
      {&admm_iterate_t::num_q, &admm_iterate_t::num_v, &admm_iterate_t::num_stages,
       &admm_iterate_t::num_feet, &admm_iterate_t::num_intervals},
      {&admm_iterate_t::subsystem},
      {}};
  seeds.push_back(seed(test::random_admm_iterate(rng, kStages, kQuadrupedQ, kQuadrupedV, kFeet),
                       iterate, "quadruped", kStages, kQuadrupedQ, kQuadrupedV, kFeet));
  seeds.push_back(seed(test::random_admm_iterate(rng, kStages, kArmRobotQ, kArmRobotV, kFeet),
                       iterate, "arm robot", kStages, kArmRobotQ, kArmRobotV, kFeet));

  const Fields<subsystem_solution_t> solution{
      {&subsystem_solution_t::num_stages, &subsystem_solution_t::num_intervals,
       &subsystem_solution_t::num_joints},
      {&subsystem_solution_t::subsystem},
      {}};
  for (const int nj : {kSubsystemJoints, kQuadrupedJoints, kArmRobotJoints})
    seeds.push_back(seed(test::random_subsystem_solution(rng, kStages, nj), solution,
                         std::to_string(nj) + " joints", kStages, nj));

  const Fields<admm_status_t> status{
      {&admm_status_t::num_subsystems, &admm_status_t::num_iterations},
      {},
      {&admm_status_t::subsystems}};
  const Fields<mpc_timing_t> timing{{&mpc_timing_t::num_subsystems, &mpc_timing_t::num_iterations},
                                    {},
                                    {&mpc_timing_t::subsystems}};
  for (const auto& [subsystems, iterations] : {std::pair{2, 1}, std::pair{3, 20}}) {
    const std::string what =
        std::to_string(subsystems) + " subsystems, " + std::to_string(iterations) + " iterations";
    seeds.push_back(seed(test::random_admm_status(rng, subsystems, iterations), status, what));
    seeds.push_back(seed(test::random_mpc_timing(rng, subsystems, iterations), timing, what));
  }

  const Fields<health_t> health{{}, {&health_t::source, &health_t::subject, &health_t::detail}, {}};
  seeds.push_back(seed(sample_health(rng, health_t::KIND_PEER_SILENT), health, "peer silent"));
  seeds.push_back(seed(sample_health(rng, health_t::KIND_SAFE_STOP), health, "safe stop"));

  const Fields<sim_control_t> control{{}, {&sim_control_t::keyframe}, {}};
  sim_control_t push = test::random_sim_control(rng);
  push.action = sim_control_t::ACTION_PUSH;
  push.keyframe = "stand";  // not used by a push, but a string the mutations find
  seeds.push_back(seed(push, control, "push"));
  sim_control_t reset = push;
  reset.action = sim_control_t::ACTION_RESET;
  seeds.push_back(seed(reset, control, "reset"));

  const Fields<motion_command_t> motion{
      {},
      {&motion_command_t::gait, &motion_command_t::end_effector_trajectory,
       &motion_command_t::source},
      {}};
  seeds.push_back(seed(sample_motion_command(rng, true), motion, "trot, circle"));
  seeds.push_back(seed(sample_motion_command(rng, false), motion, "stand"));
  return seeds;
}

}  // namespace concord::fuzz
