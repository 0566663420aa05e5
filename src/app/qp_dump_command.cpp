// `cmpc qp dump --case NAME [--horizon K] --out FILE`: writes one condensed MPC QP (the case's
// first update) in the QP text format of docs/outputs.md, with our solver's solution as the U block.
#include <cstdio>
#include <memory>

#include "app/command_registry.hpp"
#include "app/mpc_cases.hpp"
#include "cmpc/qp/qp_io.hpp"

namespace cmpc::app {

namespace {

struct DumpOptions {
  std::string case_name;
  int horizon = 0;
  std::string out;
};

int run_dump(const DumpOptions& opt) {
  MpcCase c;
  try {
    c = load_mpc_case(opt.case_name, opt.horizon);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cmpc qp dump: %s\n", e.what());
    return kExitBadInput;
  }
  c.params.structure = QpStructure::kCondensed;  // the dump writes H: the condensed form builds it
  ConvexMpc mpc(c.params);
  const MpcOutput& out = mpc.update(c.input);
  const CondensedQp& qp = mpc.last_qp();
  const int n = qp.num_variables, m = qp.num_constraints;
  QpProblem p;
  p.H = qp.H.topLeftCorner(n, n);
  p.g = qp.g.head(n);
  p.C = qp.C.topLeftCorner(m, n);
  p.lb = qp.lb.head(m);
  p.ub = qp.ub.head(m);
  const Eigen::VectorXd U = mpc.last_solution().head(n);
  try {
    write_qp(opt.out, p, out.info.status == MpcStatus::kOk ? &U : nullptr);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cmpc qp dump: %s\n", e.what());
    return kExitBadInput;
  }
  std::printf("%s: case %s, k=%d, %d variables, %d constraint rows, status %s -> %s\n", opt.out.c_str(),
              c.name.c_str(), c.params.horizon, n, m, mpc_status_name(out.info.status), opt.out.c_str());
  return out.info.status == MpcStatus::kOk ? kExitOk : kExitFailed;
}

void add_qp_dump_command(CLI::App& app, int* exit_code) {
  CLI::App* qp = subcommand_group(app, "qp", "QP tools: dump the MPC's condensed QP, solve any QP file");
  auto opt = std::make_shared<DumpOptions>();
  CLI::App* cmd = qp->add_subcommand("dump", "Write one condensed MPC QP (a bench/cases case) to a text file");
  cmd->add_option("--case", opt->case_name, "case name in bench/cases (" + case_names_text() + ") or a case file")->required();
  cmd->add_option("--horizon", opt->horizon, "override the horizon (steps)")->check(CLI::Range(1, kMaxHorizon));
  cmd->add_option("--out", opt->out, "output file")->required();
  cmd->callback([opt, exit_code] { *exit_code = run_dump(*opt); });
}

const bool kRegistered = register_command(&add_qp_dump_command);

}  // namespace

}  // namespace cmpc::app
