#include <fmt/format.h>

#include "commands.h"
#include "flags.h"
#include "trajbench/core/error.h"
#include "trajbench/problems/delta_robot.h"

namespace trajbench::cli {
namespace {

constexpr int kNoSolution = 1;  // a valid question whose answer is "none"

struct RobotArguments {
  std::vector<double> values;
  std::string geometry;  // "s_B,s_P,L,l"
};

DeltaRobot MakeRobot(const RobotArguments& args) {
  DeltaGeometry geometry;
  if (!args.geometry.empty()) {
    const auto lengths = ParseNumbers(args.geometry, "--geometry");
    if (lengths.size() != 4)
      throw InputError(
          fmt::format("--geometry = \"{}\": needs 4 lengths s_B,s_P,L,l (mm)", args.geometry));
    geometry = {lengths[0], lengths[1], lengths[2], lengths[3]};
  }
  geometry.Validate("--geometry");
  return DeltaRobot(geometry);
}

void PrintMeasures(const DeltaRobot& robot, const Eigen::Vector3d& angles,
                   const Eigen::Vector3d& position) {
  const DeltaJacobian jacobian = robot.Jacobian(angles, position);
  fmt::print(
      "singularity measure {:.4f} (serial {:.4f}, parallel {:.4f}); conditioning {:.4f}; "
      "knees {}\n",
      jacobian.SingularityMeasure(), jacobian.SerialMeasure(), jacobian.ParallelMeasure(),
      jacobian.Conditioning(), jacobian.KneesOut() ? "out" : "in (another working mode)");
}

int Inverse(const RobotArguments& args) {
  const DeltaRobot robot = MakeRobot(args);
  const Eigen::Vector3d p(args.values[0], args.values[1], args.values[2]);
  const auto angles = robot.InverseKinematics(p);
  if (!angles) {
    fmt::print("unreachable: eq. (1) has no real solution at ({}, {}, {}) mm\n", p.x(), p.y(),
               p.z());
    return kNoSolution;
  }
  fmt::print("theta = ({:.6f}, {:.6f}, {:.6f}) deg\n", RadiansToDegrees((*angles)[0]),
             RadiansToDegrees((*angles)[1]), RadiansToDegrees((*angles)[2]));
  PrintMeasures(robot, *angles, p);
  return 0;
}

int Forward(const RobotArguments& args) {
  const DeltaRobot robot = MakeRobot(args);
  const Eigen::Vector3d angles(DegreesToRadians(args.values[0]), DegreesToRadians(args.values[1]),
                               DegreesToRadians(args.values[2]));
  const auto p = robot.ForwardKinematics(angles);
  if (!p) {
    fmt::print("no assembly: the forearms cannot reach a common point at ({}, {}, {}) deg\n",
               args.values[0], args.values[1], args.values[2]);
    return kNoSolution;
  }
  fmt::print("P = ({:.6f}, {:.6f}, {:.6f}) mm\n", p->x(), p->y(), p->z());
  PrintMeasures(robot, angles, *p);
  return 0;
}

}  // namespace

Command AddRobotCommand(CLI::App& app) {
  auto* command = app.add_subcommand(
      "robot", "delta robot kinematics: ik X Y Z (mm) or fk T1 T2 T3 (deg); exit 1: no solution");
  command->require_subcommand(1);
  auto args = std::make_shared<RobotArguments>();
  auto* ik = command->add_subcommand("ik", "drive angles (deg) of a platform position (mm)");
  auto* fk = command->add_subcommand("fk", "platform position (mm) of drive angles (deg)");
  ik->add_option("position", args->values, "X Y Z in mm")
      ->expected(3)
      ->required()
      ->check(kFiniteReal);
  fk->add_option("angles", args->values, "theta1 theta2 theta3 in deg")
      ->expected(3)
      ->required()
      ->check(kFiniteReal);
  for (auto* sub : {ik, fk}) {
    sub->add_option("--geometry", args->geometry,
                    "s_B,s_P,L,l in mm (default 400,100,300,700; IRB 340: 567,76,524,1244)");
  }
  return {command, [args, ik] { return ik->parsed() ? Inverse(*args) : Forward(*args); }};
}

}  // namespace trajbench::cli
