#include "behaviors/fuzzy_blender.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <fl/Headers.h>

#include "geometry/geometry.hpp"

namespace tino::behaviors {

namespace {

// The rule base. Each rule's first term is its behavior's context.
constexpr const char* kRules[] = {
    // GoToward. Its context is Saphira's "not near an object": clear ahead and at the front corners.
    "if cxt_goto is active and front is not close and front_left is not close and front_right is not close "
    "and goal_bearing is hard_left then turn is hard_left and speed is stop",
    "if cxt_goto is active and front is not close and front_left is not close and front_right is not close "
    "and goal_bearing is hard_right then turn is hard_right and speed is stop",
    "if cxt_goto is active and front is not close and front_left is not close and front_right is not close "
    "and goal_bearing is left then turn is left and speed is slow",
    "if cxt_goto is active and front is not close and front_left is not close and front_right is not close "
    "and goal_bearing is right then turn is right and speed is slow",
    "if cxt_goto is active and front is not close and front_left is not close and front_right is not close "
    "and goal_bearing is ahead and goal_distance is far then turn is zero and speed is fast",
    "if cxt_goto is active and front is not close and front_left is not close and front_right is not close "
    "and goal_bearing is ahead and goal_distance is near then turn is zero and speed is slow",
    // Face
    "if cxt_face is active and goal_bearing is hard_left then turn is hard_left and speed is stop",
    "if cxt_face is active and goal_bearing is hard_right then turn is hard_right and speed is stop",
    "if cxt_face is active and goal_bearing is left then turn is left and speed is stop",
    "if cxt_face is active and goal_bearing is right then turn is right and speed is stop",
    "if cxt_face is active and goal_bearing is ahead then turn is zero and speed is stop",
    // Avoid: its context is "an object in front", the close terms of each rule.
    "if cxt_avoid is active and front is close then speed is stop",
    "if cxt_avoid is active and front is close and side_balance is left_freer then turn is hard_left",
    "if cxt_avoid is active and front is close and side_balance is right_freer then turn is hard_right",
    "if cxt_avoid is active and front_left is close then turn is right",
    "if cxt_avoid is active and front_right is close then turn is left",
    "if cxt_avoid is active and front is not close and front_left is close then speed is slow",
    "if cxt_avoid is active and front is not close and front_right is close then speed is slow",
    "if cxt_avoid is active and left is close then turn is right",
    "if cxt_avoid is active and right is close then turn is left",
};

fl::InputVariable* input(fl::Engine& engine, const char* name, double min, double max) {
  auto* variable = new fl::InputVariable(name, min, max);  // the engine owns its variables
  variable->setLockValueInRange(true);
  engine.addInputVariable(variable);
  return variable;
}

fl::OutputVariable* output(fl::Engine& engine, const char* name, double min, double max) {
  auto* variable = new fl::OutputVariable(name, min, max);
  variable->setAggregation(new fl::Maximum);
  variable->setDefuzzifier(new fl::Centroid(200));
  variable->setDefaultValue(0);  // no rule fired: stand still, never NaN
  variable->setLockPreviousValue(false);
  engine.addOutputVariable(variable);
  return variable;
}

}  // namespace

struct FuzzyBlender::Engine {
  fl::Engine engine;
  fl::InputVariable *cxt_goto, *cxt_face, *cxt_avoid, *bearing, *distance, *front, *front_left, *front_right, *left, *right, *balance;
  fl::OutputVariable *turn, *speed;

  Engine() {
    cxt_goto = input(engine, "cxt_goto", 0, 1);
    cxt_face = input(engine, "cxt_face", 0, 1);
    cxt_avoid = input(engine, "cxt_avoid", 0, 1);
    for (auto* context : {cxt_goto, cxt_face, cxt_avoid}) context->addTerm(new fl::Ramp("active", 0, 1));

    bearing = input(engine, "goal_bearing", -180, 180);  // degrees, positive to the left
    // Up to about 45 degrees off the goal the robot turns while it drives; beyond, on the spot.
    bearing->addTerm(new fl::Ramp("hard_right", -45, -100));
    bearing->addTerm(new fl::Triangle("right", -70, -25, 0));
    bearing->addTerm(new fl::Triangle("ahead", -8, 0, 8));
    bearing->addTerm(new fl::Triangle("left", 0, 25, 70));
    bearing->addTerm(new fl::Ramp("hard_left", 45, 100));

    distance = input(engine, "goal_distance", 0, 20000);  // mm
    distance->addTerm(new fl::Ramp("near", 900, 150));
    distance->addTerm(new fl::Ramp("far", 300, 1500));

    front = input(engine, "front", 0, 5000);  // mm from the robot's centre
    front->addTerm(new fl::Ramp("close", 750, 450));
    front_left = input(engine, "front_left", 0, 5000);
    front_left->addTerm(new fl::Ramp("close", 650, 380));
    front_right = input(engine, "front_right", 0, 5000);
    front_right->addTerm(new fl::Ramp("close", 650, 380));
    left = input(engine, "left", 0, 5000);
    left->addTerm(new fl::Ramp("close", 400, 280));
    right = input(engine, "right", 0, 5000);
    right->addTerm(new fl::Ramp("close", 400, 280));
    balance = input(engine, "side_balance", -5000, 5000);  // left clearance - right clearance
    balance->addTerm(new fl::Ramp("left_freer", 0, 400));
    balance->addTerm(new fl::Ramp("right_freer", 0, -400));

    turn = output(engine, "turn", -60, 60);  // deg/s, positive to the left
    turn->addTerm(new fl::Triangle("hard_right", -60, -45, -30));
    turn->addTerm(new fl::Triangle("right", -30, -15, 0));
    turn->addTerm(new fl::Triangle("zero", -4, 0, 4));
    turn->addTerm(new fl::Triangle("left", 0, 15, 30));
    turn->addTerm(new fl::Triangle("hard_left", 30, 45, 60));
    speed = output(engine, "speed", -100, 400);  // mm/s
    speed->addTerm(new fl::Triangle("stop", -40, 0, 40));
    speed->addTerm(new fl::Triangle("slow", 60, 130, 200));
    speed->addTerm(new fl::Triangle("fast", 250, 350, 400));

    auto* rules = new fl::RuleBlock("blend");
    rules->setConjunction(new fl::Minimum);  // Saphira: context AND desirability by min
    rules->setDisjunction(new fl::Maximum);
    rules->setImplication(new fl::Minimum);
    rules->setActivation(new fl::General);
    engine.addRuleBlock(rules);
    for (const char* rule : kRules) rules->addRule(fl::Rule::parse(rule, &engine));
    std::string status;
    if (!engine.isReady(&status)) throw std::logic_error("the fuzzy rule base is incomplete: " + status);
  }
};

FuzzyBlender::FuzzyBlender() : engine_(std::make_unique<Engine>()) {}
FuzzyBlender::~FuzzyBlender() = default;
FuzzyBlender::FuzzyBlender(FuzzyBlender&&) noexcept = default;
FuzzyBlender& FuzzyBlender::operator=(FuzzyBlender&&) noexcept = default;

void FuzzyBlender::begin_cycle() {
  goal_.reset();
  face_.reset();
  goal_context_ = face_context_ = avoid_context_ = 0;
  max_speed_ = 1e9;
}

void FuzzyBlender::want_goal(map::Point goal, double context, double max_speed_mm_s) {
  goal_ = goal;
  goal_context_ = std::max(goal_context_, context);
  max_speed_ = std::min(max_speed_, max_speed_mm_s);
}

void FuzzyBlender::want_face(map::Point target, double context) {
  face_ = target;
  face_context_ = std::max(face_context_, context);
}

void FuzzyBlender::want_avoid(double context) { avoid_context_ = std::max(avoid_context_, context); }

bool FuzzyBlender::idle() const { return !goal_ && !face_ && avoid_context_ == 0; }

MotionCommand FuzzyBlender::evaluate(const Lps& lps) {
  inputs_ = {};
  if (idle()) return {};
  // Facing wins the goal input when both are asked (sensing stands still).
  const std::optional<map::Point> target = face_ ? face_ : goal_;
  inputs_.cxt_goto = face_ ? 0 : goal_context_;
  inputs_.cxt_face = face_context_;
  inputs_.cxt_avoid = avoid_context_;
  if (target) {
    inputs_.goal_bearing_deg = geometry::rad_to_deg(lps.bearing_to(*target));
    inputs_.goal_distance_mm = lps.distance_to(*target);
  }
  inputs_.front_mm = lps.clearance(geometry::deg_to_rad(-20), geometry::deg_to_rad(20));
  inputs_.front_left_mm = lps.clearance(geometry::deg_to_rad(25), geometry::deg_to_rad(55));
  inputs_.front_right_mm = lps.clearance(geometry::deg_to_rad(-55), geometry::deg_to_rad(-25));
  inputs_.left_mm = lps.clearance(geometry::deg_to_rad(55), geometry::deg_to_rad(110));
  inputs_.right_mm = lps.clearance(geometry::deg_to_rad(-110), geometry::deg_to_rad(-55));
  inputs_.side_balance_mm = lps.clearance(geometry::deg_to_rad(25), geometry::deg_to_rad(100)) - lps.clearance(geometry::deg_to_rad(-100), geometry::deg_to_rad(-25));

  auto& e = *engine_;
  e.cxt_goto->setValue(inputs_.cxt_goto);
  e.cxt_face->setValue(inputs_.cxt_face);
  e.cxt_avoid->setValue(inputs_.cxt_avoid);
  e.bearing->setValue(inputs_.goal_bearing_deg);
  e.distance->setValue(inputs_.goal_distance_mm);
  e.front->setValue(inputs_.front_mm);
  e.front_left->setValue(inputs_.front_left_mm);
  e.front_right->setValue(inputs_.front_right_mm);
  e.left->setValue(inputs_.left_mm);
  e.right->setValue(inputs_.right_mm);
  e.balance->setValue(inputs_.side_balance_mm);
  e.engine.process();

  MotionCommand command;
  command.vel_mm_s = std::min(e.speed->getValue(), max_speed_);
  command.rot_vel_rad_s = geometry::deg_to_rad(e.turn->getValue());
  if (!std::isfinite(command.vel_mm_s) || !std::isfinite(command.rot_vel_rad_s)) return {};
  return command;
}

}  // namespace tino::behaviors
