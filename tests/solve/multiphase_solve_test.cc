#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <string>

#include "ocplab/problems/validation/validation_problems.h"
#include "ocplab/solve/multiphase_solve.h"
#include "ocplab/solvers/registry.h"
#include "ocplab/transcriptions/registry.h"

TEST_CASE("multiphase_solve: scratch launch") {
  const auto problem = ocplab::problems::ValidationProblems().Find("launch-ascent").MakeMultiPhase();
  for (auto [name, nodes, seg] : {std::tuple{"lgr", 8, 2}, {"hermite-simpson", 20, 1}}) {
  ocplab::MultiPhaseSolveOptions options;
  options.solve.nodes = nodes;
  options.solve.segments = seg;
  options.solve.transcription = ocplab::transcriptions::MakeTranscription(name);
  options.solve.solver_options.verbosity = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const auto result = ocplab::SolveMultiPhase(problem, options);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (auto& v : result.verification().phases) std::cout << "   phase " << v.max_relative_state_error << " path " << v.max_path_violation << " b " << v.max_boundary_violation << "\n";
  for (auto& v : result.verification().linkages) std::cout << "   link " << v.junction_error << " viol " << v.violation << "\n";
  std::cout << name << " " << nodes << " it " << result.solver_result().iterations << " " << ocplab::solvers::ToString(result.status()) << " J " << std::setprecision(12) << result.objective()
            << " err " << (result.objective() - problem->reference->objective) / problem->reference->objective << " ver " << result.verification().max_relative_state_error << " " << result.verdict().reason << " n " << result.nlp().num_variables() << " s " << secs << "\n";
  for (auto& d : result.derived()) std::cout << "  " << d.name << " " << d.value << "\n";
  }
}

TEST_CASE("multiphase_solve: scratch hohmann") {
  const auto problem = ocplab::problems::ValidationProblems().Find("two-impulse-transfer").MakeMultiPhase();
  for (auto [name, nodes, seg] : {std::tuple{"lgr", 10, 4}, {"lgr", 12, 8}, {"hermite-simpson", 50, 1}}) {
  ocplab::MultiPhaseSolveOptions options;
  options.solve.nodes = nodes;
  options.solve.segments = seg;
  options.solve.solver_options.tolerance = 1e-10;
  options.solve.solver_options.constraint_tolerance = 1e-12;

  options.solve.transcription = ocplab::transcriptions::MakeTranscription(name);
  const auto result = ocplab::SolveMultiPhase(problem, options);
  for (auto& v : result.verification().phases) std::cout << "   phase " << v.max_relative_state_error << " path " << v.max_path_violation << " b " << v.max_boundary_violation << "\n";
  for (auto& v : result.verification().linkages) std::cout << "   link " << v.junction_error << " viol " << v.violation << "\n";
  std::cout << name << " " << nodes << " it " << result.solver_result().iterations << " " << ocplab::solvers::ToString(result.status()) << " J " << std::setprecision(12) << result.objective()
            << " err " << (result.objective() - problem->reference->objective) / problem->reference->objective << " ver " << result.verification().max_relative_state_error << " " << result.verdict().reason << "\n";
  for (auto& d : result.derived()) std::cout << "  " << d.name << " " << d.value << "\n";
  { std::vector<double> x(4); const double t = result.phases()[0].trajectory.tf; result.phases()[0].trajectory.State(t, x); std::cout << "  circle err " << x[0]-std::cos(t) << " " << x[1]-std::sin(t) << " " << x[2]+std::sin(t) << " " << x[3]-std::cos(t) << " viol " << result.solver_result().max_constraint_violation << "\n"; }
  { const auto& nlp = result.nlp(); auto w = nlp.MakeWorkspace(); Eigen::VectorXd c(nlp.num_constraints()); nlp.Constraints(ocplab::AsSpan(result.solver_result().x), *w, ocplab::AsSpan(c)); for (int r = 0; r < c.size(); ++r) { double v = std::max(nlp.constraint_lower()[r] - c[r], c[r] - nlp.constraint_upper()[r]); if (v > 1e-9) std::cout << "   row " << r << " v " << v << "\n"; } for (int k = 0; k < 3; ++k) std::cout << "   phase row " << nlp.phase_row(k) << "\n"; const auto& x = result.solver_result().x; for (int j = 0; j < x.size(); ++j) { double v = std::max(nlp.variable_lower()[j] - x[j], x[j] - nlp.variable_upper()[j]); if (v > 1e-9) std::cout << "   var " << j << " v " << v << "\n"; } }
  std::cout << "  t1 " << result.phases()[0].trajectory.tf << " t2 " << result.phases()[1].trajectory.tf << "\n";
  }
}

TEST_CASE("multiphase_solve: scratch") {
  const auto problem = ocplab::problems::ValidationProblems().Find("bryson-denham-3-phase").MakeMultiPhase();
  for (auto [name, nodes, seg] : {std::tuple{"hermite-simpson", 4, 1}, {"hermite-simpson", 20, 1}, {"lgr", 4, 1}, {"lgr", 6, 1}, {"lgl", 5, 1}, {"lgl", 6, 1}, {"lgl", 4, 2}, {"trapezoidal", 20, 1}, {"multiple-shooting", 10, 1}}) {

  ocplab::MultiPhaseSolveOptions options;
  options.solve.nodes = nodes;
  options.solve.segments = seg;
  options.solve.solver_options.tolerance = 1e-12;

  options.solve.transcription = ocplab::transcriptions::MakeTranscription(name);
  const auto result = ocplab::SolveMultiPhase(problem, options);
  std::cout << name << " " << nodes << " it " << result.solver_result().iterations << " " << ocplab::solvers::ToString(result.status()) << " J " << std::setprecision(12) << result.objective()
            << " t1 " << result.phases()[0].trajectory.tf << " t2 " << result.phases()[1].trajectory.tf
            << " ver " << result.verification().max_relative_state_error << " " << result.verdict().reason << "\n";
  for (auto& v : result.verification().phases) std::cout << "   phase " << v.max_relative_state_error << " path " << v.max_path_violation << " b " << v.max_boundary_violation << "\n";
  for (auto& v : result.verification().linkages) std::cout << "   link " << v.junction_error << " viol " << v.violation << "\n";
  }
}

#include "tests/support/derivative_checks.h"
#include "ocplab/transcriptions/multiphase_program.h"

TEST_CASE("multiphase_solve: scratch derivatives") {
  const auto problem = ocplab::problems::ValidationProblems().Find("bryson-denham-3-phase").MakeMultiPhase();
  for (const char* name : {"hermite-simpson", "trapezoidal", "lgr"}) {
    auto t = ocplab::transcriptions::MakeTranscription(name);
    std::vector<ocplab::transcriptions::PhaseTranscription> phases(3, {std::shared_ptr<const ocplab::transcriptions::Transcription>(std::move(t)), {}});
    for (auto& p : phases) p.mesh = p.transcription->DefaultMesh(3, 1);
    ocplab::transcriptions::MultiPhaseProgram nlp(*problem, phases);
    Eigen::VectorXd x = nlp.initial_point() + 0.01 * Eigen::VectorXd::Random(nlp.num_variables());
    Eigen::VectorXd lambda = Eigen::VectorXd::Random(nlp.num_constraints());
    auto work = nlp.MakeWorkspace();
    const auto d = ocplab::test::EvaluateWithFiniteDifferences(nlp, ocplab::AsSpan(x), 0.7, ocplab::AsSpan(lambda), *work);
    std::cout << name << " g " << ocplab::test::RelativeError(d.gradient, d.fd_gradient) << " J " << ocplab::test::RelativeError(d.jacobian, d.fd_jacobian)
              << " H " << ocplab::test::RelativeError(d.hessian, d.fd_hessian) << "\n";
  }
}

#include "ocplab/papers/paper_problems.h"
TEST_CASE("multiphase_solve: scratch formation derivatives") {
  const auto problem = ocplab::papers::PaperProblems().Find("formation-impulse").MakeMultiPhase({"impulse_time=free"});
  auto t = std::shared_ptr<const ocplab::transcriptions::Transcription>(ocplab::transcriptions::MakeTranscription("lgr"));
  std::vector<ocplab::transcriptions::PhaseTranscription> phases(2, {t, t->DefaultMesh(4, 2)});
  ocplab::transcriptions::MultiPhaseProgram nlp(*problem, phases);
  Eigen::VectorXd x = nlp.initial_point();
  Eigen::VectorXd lambda = Eigen::VectorXd::Random(nlp.num_constraints());
  auto work = nlp.MakeWorkspace();
  const auto d = ocplab::test::EvaluateWithFiniteDifferences(nlp, ocplab::AsSpan(x), 0.7, ocplab::AsSpan(lambda), *work);
  std::cout << " g " << ocplab::test::RelativeError(d.gradient, d.fd_gradient) << " J " << ocplab::test::RelativeError(d.jacobian, d.fd_jacobian)
            << " H " << ocplab::test::RelativeError(d.hessian, d.fd_hessian) << "\n";
  Eigen::MatrixXd diff = (d.jacobian - d.fd_jacobian).cwiseAbs();
  Eigen::Index r, c; double m = diff.maxCoeff(&r, &c);
  std::cout << "max J diff " << m << " at " << r << "," << c << " " << d.jacobian(r,c) << " vs " << d.fd_jacobian(r,c) << " n " << nlp.num_variables() << " m " << nlp.num_constraints() << "\n";
  Eigen::MatrixXd hd = (d.hessian - d.fd_hessian).cwiseAbs();
  m = hd.maxCoeff(&r, &c);
  std::cout << "max H diff " << m << " at " << r << "," << c << " " << d.hessian(r,c) << " vs " << d.fd_hessian(r,c) << "\n";
}

#include "ocplab/papers/geo_reproduction.h"
TEST_CASE("multiphase_solve: scratch geo") {
  namespace geo = ocplab::problems::geo;
  for (auto [window, parts] : {std::pair{1.0, 2}, {0.5, 2}, {0.5, 1}, {1.0, 1}}) {
    geo::StationKeepingOptions o;
    o.station_longitude_deg = 128.2;
    o.initial = geo::Table1Elements(128.2);
    o.ns_strategy = geo::NsStrategy::kMftWindow;
    o.ns_burn_solver = ocplab::papers::MakeNsBurnSolver();
    o.ns_window_days = window;
    o.ns_burn_parts = parts;
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = geo::PlanStationKeeping(o);
    std::cout << "window " << window << " parts " << parts << " ns " << r.ns_dv_m_s << " max i " << r.max_inclination_deg << " fail " << r.mft_failures
              << " s " << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << "\n";
  }
}
