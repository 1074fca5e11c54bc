#include "ocplab/core/multiphase_problem.h"

#include <algorithm>
#include <cmath>

#include "ocplab/core/error.h"

namespace ocplab {
namespace {

/// Smoothing of the jump norm relative to the largest scale of its components.
constexpr double kNormSmoothing = 1e-9;

double StateScale(const Problem& phase, int i) {
  const std::vector<double>& scales = phase.setup().scales.states;
  return scales.empty() ? 1.0 : scales[i];
}

EndpointArgument Time(int phase, PhaseEnd end) {
  return {EndpointArgument::Kind::kTime, phase, end, 0};
}
EndpointArgument State(int phase, PhaseEnd end, int i) {
  return {EndpointArgument::Kind::kState, phase, end, i};
}
EndpointArgument Global(int index) {
  return {EndpointArgument::Kind::kGlobal, -1, PhaseEnd::kEnd, index};
}

}  // namespace

void MultiPhaseProblem::SetIdentity(std::string name, ParameterValues parameters) {
  name_ = std::move(name);
  parameters_ = std::move(parameters);
}

int MultiPhaseProblem::AddPhase(std::string name, std::shared_ptr<const Problem> phase) {
  if (name.empty()) throw InvalidInput("phase name", "\"\"", "a non-empty name");
  if (std::find(phase_names_.begin(), phase_names_.end(), name) != phase_names_.end()) {
    throw InvalidInput("phase name", name, "a name not used by another phase");
  }
  if (!phase) throw InvalidInput("phase " + name, "none", "a problem");
  phases_.push_back(std::move(phase));
  phase_names_.push_back(std::move(name));
  return num_phases() - 1;
}

int MultiPhaseProblem::PhaseIndex(const PhaseRef& phase, const std::string& what) const {
  if (const int* index = std::get_if<int>(&phase.ref)) {
    if (*index < 0 || *index >= num_phases()) {
      throw InvalidInput(what, "phase " + std::to_string(*index),
                         num_phases() == 0 ? "a phase added before it"
                                           : "a phase index in [0, " +
                                                 std::to_string(num_phases() - 1) + "]");
    }
    return *index;
  }
  const std::string& name = std::get<std::string>(phase.ref);
  const auto found = std::find(phase_names_.begin(), phase_names_.end(), name);
  if (found == phase_names_.end()) {
    std::string allowed;
    for (const auto& n : phase_names_) allowed += (allowed.empty() ? "" : ", ") + n;
    throw InvalidInput(what, "phase '" + name + "'",
                       allowed.empty() ? "a phase added before it" : "one of: " + allowed);
  }
  return static_cast<int>(found - phase_names_.begin());
}

int MultiPhaseProblem::AddStatic(StaticParameter parameter) {
  const std::string what = "static parameter " + parameter.name;
  if (parameter.name.empty()) throw InvalidInput("static parameter name", "\"\"", "a non-empty name");
  if (!(parameter.lower <= parameter.upper)) {
    throw InvalidInput(what, FormatNumber(parameter.lower) + " > " + FormatNumber(parameter.upper),
                       "lower <= upper");
  }
  if (!(parameter.scale > 0.0) || !std::isfinite(parameter.scale)) {
    throw InvalidInput(what + " scale", FormatNumber(parameter.scale), "a finite number > 0");
  }
  static_globals_.push_back(static_cast<int>(globals_.size()));
  globals_.push_back({parameter.name, parameter.lower, parameter.upper, parameter.guess,
                      parameter.scale});
  return static_cast<int>(static_globals_.size()) - 1;
}

void MultiPhaseProblem::CheckStatics(const std::vector<int>& statics, int declared,
                                     const std::string& what) const {
  if (static_cast<int>(statics.size()) != declared) {
    throw InvalidInput(what + " statics", std::to_string(statics.size()) + " indices",
                       std::to_string(declared) + " (as its kDimensions.statics declares)");
  }
  for (int s : statics) {
    if (s < 0 || s >= static_cast<int>(static_globals_.size())) {
      throw InvalidInput(what + " statics", std::to_string(s),
                         static_globals_.empty()
                             ? "a static parameter added before it (there are none)"
                             : "an index in [0, " + std::to_string(static_globals_.size() - 1) + "]");
    }
  }
}

void MultiPhaseProblem::CheckBounds(const Bounds& bounds, int size, const std::string& what) {
  if (bounds.lower.size() != bounds.upper.size() || bounds.size() != size) {
    throw InvalidInput(what + " bounds", std::to_string(bounds.size()) + " entries",
                       std::to_string(size) + " entries");
  }
  for (int i = 0; i < size; ++i) {
    if (!(bounds.lower[i] <= bounds.upper[i])) {
      throw InvalidInput(what + " bounds[" + std::to_string(i) + "]",
                         FormatNumber(bounds.lower[i]) + " > " + FormatNumber(bounds.upper[i]),
                         "lower <= upper");
    }
  }
}

void MultiPhaseProblem::CheckEndpointTerm(const std::vector<int>& statics, int declared_statics,
                                          const Bounds& bounds, std::vector<double>& row_scales,
                                          int rows, const std::string& what) const {
  CheckStatics(statics, declared_statics, what);
  CheckBounds(bounds, rows, what);
  if (row_scales.empty()) row_scales.assign(rows, 1.0);
  if (static_cast<int>(row_scales.size()) != rows) {
    throw InvalidInput(what + " row scales", std::to_string(row_scales.size()),
                       std::to_string(rows) + " entries (or none)");
  }
}

void MultiPhaseProblem::BindParameter(PhaseRef phase, int parameter, int static_index) {
  const int k = PhaseIndex(phase, "parameter binding");
  const std::string what = "parameter binding of phase " + phase_names_[k];
  const int np = phases_[k]->dimensions().parameters;
  if (parameter < 0 || parameter >= np) {
    throw InvalidInput(what, "parameter " + std::to_string(parameter),
                       np == 0 ? "a phase with parameters (it has none)"
                               : "an index in [0, " + std::to_string(np - 1) + "]");
  }
  CheckStatics({static_index}, 1, what);
  const int global = static_globals_[static_index];
  EndpointTerm term;
  term.kind = EndpointTerm::Kind::kBinding;
  term.name = what;
  term.function = std::make_shared<AffineEndpointFunction>(2, std::vector<double>{1.0, -1.0},
                                                           std::vector<double>{0.0});
  term.arguments = {{EndpointArgument::Kind::kParameter, k, PhaseEnd::kStart, parameter},
                    Global(global)};
  term.bounds = Bounds::Fixed({0.0});
  term.row_scales = {1.0 / globals_[global].scale};
  terms_.push_back(std::move(term));
}

std::vector<int> MultiPhaseProblem::AddJumps(std::vector<Jump> jumps, int linkage, int to,
                                             const std::string& what) {
  const Problem& phase = *phases_[to];
  const int nx = phase.dimensions().states;
  std::vector<int> indices;
  for (Jump& jump : jumps) {
    const std::string field = what + " jump " + jump.name;
    if (jump.name.empty()) throw InvalidInput(what + " jump name", "\"\"", "a non-empty name");
    const int n = static_cast<int>(jump.components.size());
    if (n == 0) throw InvalidInput(field + " components", "none", "one or more state indices");
    for (int c : jump.components) {
      if (c < 0 || c >= nx) {
        throw InvalidInput(field + " components", std::to_string(c),
                           "a state index of phase " + phase_names_[to] + " in [0, " +
                               std::to_string(nx - 1) + "]");
      }
    }
    if (jump.bounds.size() == 0) jump.bounds = Bounds::Free(n);
    CheckBounds(jump.bounds, n, field);
    if (jump.guess.empty()) jump.guess.assign(n, 0.0);
    if (jump.scales.empty()) {
      for (int c : jump.components) jump.scales.push_back(StateScale(phase, c));
    }
    if (static_cast<int>(jump.guess.size()) != n || static_cast<int>(jump.scales.size()) != n) {
      throw InvalidInput(field + " guess and scales",
                         std::to_string(jump.guess.size()) + " and " +
                             std::to_string(jump.scales.size()) + " entries",
                         std::to_string(n) + " entries each (or none)");
    }
    for (double scale : jump.scales) {
      if (!(scale > 0.0) || !std::isfinite(scale)) {
        throw InvalidInput(field + " scales", FormatNumber(scale), "finite numbers > 0");
      }
    }
    if (jump.cost != JumpCost::kNone && !(jump.weight > 0.0 && std::isfinite(jump.weight))) {
      throw InvalidInput(field + " weight", FormatNumber(jump.weight), "a finite number > 0");
    }
    JumpRecord record{jump, linkage, static_cast<int>(globals_.size())};
    for (int j = 0; j < n; ++j) {
      const std::vector<std::string>& names = phase.setup().state_names;
      const int c = jump.components[j];
      globals_.push_back({jump.name + "." + (c < static_cast<int>(names.size()) ? names[c]
                                                                                 : std::to_string(c)),
                          jump.bounds.lower[j], jump.bounds.upper[j], jump.guess[j],
                          jump.scales[j]});
    }
    indices.push_back(static_cast<int>(jumps_.size()));
    jumps_.push_back(std::move(record));
  }
  return indices;
}

void MultiPhaseProblem::AddJumpCosts(const std::vector<int>& jumps) {
  for (int index : jumps) {
    const JumpRecord& record = jumps_[index];
    if (record.jump.cost == JumpCost::kNone) continue;
    const int n = static_cast<int>(record.jump.components.size());
    EndpointTerm term;
    term.kind = EndpointTerm::Kind::kJumpCost;
    term.name = "cost of jump " + record.jump.name;
    const double largest = *std::max_element(record.jump.scales.begin(), record.jump.scales.end());
    term.function = std::make_shared<JumpCostFunction>(n, record.jump.cost, record.jump.weight,
                                                       kNormSmoothing * largest);
    for (int j = 0; j < n; ++j) term.arguments.push_back(Global(record.first_global + j));
    term.objective = true;
    terms_.push_back(std::move(term));
  }
}

int MultiPhaseProblem::Link(PhaseRef from, PhaseRef to, std::vector<Jump> jumps) {
  const int a = PhaseIndex(from, "linkage from");
  const int b = PhaseIndex(to, "linkage to");
  const std::string what = "linkage " + phase_names_[a] + " -> " + phase_names_[b];
  if (a == b) throw InvalidInput(what, "a phase linked to itself", "two different phases");
  const int nx = phases_[a]->dimensions().states;
  if (phases_[b]->dimensions().states != nx) {
    throw InvalidInput(what, std::to_string(nx) + " states -> " +
                                 std::to_string(phases_[b]->dimensions().states) + " states",
                       "phases with as many states (continuity), or a linkage function");
  }
  const int linkage = static_cast<int>(linkages_.size());
  const std::vector<int> jump_indices = AddJumps(std::move(jumps), linkage, b, what);
  int components = 0;
  for (int j : jump_indices) components += static_cast<int>(jumps_[j].jump.components.size());

  // c = [t_b - t_a; x_b - x_a - E dv] over w = [t_a, x_a, t_b, x_b, dv].
  const int inputs = 2 + 2 * nx + components;
  std::vector<double> matrix((1 + nx) * inputs, 0.0);
  matrix[0] = -1.0;
  matrix[1 + nx] = 1.0;
  for (int i = 0; i < nx; ++i) {
    matrix[(1 + i) * inputs + 1 + i] = -1.0;
    matrix[(1 + i) * inputs + 2 + nx + i] = 1.0;
  }
  int column = 2 + 2 * nx;
  EndpointTerm term;
  term.kind = EndpointTerm::Kind::kLinkage;
  term.name = what;
  term.arguments.push_back(Time(a, PhaseEnd::kEnd));
  for (int i = 0; i < nx; ++i) term.arguments.push_back(State(a, PhaseEnd::kEnd, i));
  term.arguments.push_back(Time(b, PhaseEnd::kStart));
  for (int i = 0; i < nx; ++i) term.arguments.push_back(State(b, PhaseEnd::kStart, i));
  for (int j : jump_indices) {
    const JumpRecord& record = jumps_[j];
    for (size_t c = 0; c < record.jump.components.size(); ++c, ++column) {
      matrix[(1 + record.jump.components[c]) * inputs + column] = -1.0;
      term.arguments.push_back(Global(record.first_global + static_cast<int>(c)));
    }
  }
  term.function = std::make_shared<AffineEndpointFunction>(
      inputs, std::move(matrix), std::vector<double>(1 + nx, 0.0));
  term.bounds = Bounds::Fixed(std::vector<double>(1 + nx, 0.0));
  term.row_scales.push_back(1.0 / phases_[b]->setup().scales.time);
  for (int i = 0; i < nx; ++i) term.row_scales.push_back(1.0 / StateScale(*phases_[b], i));
  linkages_.push_back({a, b, {}, what, jump_indices, static_cast<int>(terms_.size()), true});
  terms_.push_back(std::move(term));
  AddJumpCosts(jump_indices);
  return linkage;
}

int MultiPhaseProblem::Start(PhaseRef phase, std::vector<double> state_before,
                             std::vector<Jump> jumps) {
  const int b = PhaseIndex(phase, "start");
  const std::string what = "start of " + phase_names_[b];
  const int nx = phases_[b]->dimensions().states;
  if (static_cast<int>(state_before.size()) != nx) {
    throw InvalidInput(what + " state", std::to_string(state_before.size()) + " entries",
                       std::to_string(nx) + " (the phase's states)");
  }
  const int linkage = static_cast<int>(linkages_.size());
  const std::vector<int> jump_indices = AddJumps(std::move(jumps), linkage, b, what);
  int components = 0;
  for (int j : jump_indices) components += static_cast<int>(jumps_[j].jump.components.size());
  // c = x_b - E dv - x_before over w = [x_b, dv].
  const int inputs = nx + components;
  std::vector<double> matrix(nx * inputs, 0.0), offset(nx);
  EndpointTerm term;
  term.kind = EndpointTerm::Kind::kLinkage;
  term.name = what;
  for (int i = 0; i < nx; ++i) {
    matrix[i * inputs + i] = 1.0;
    offset[i] = -state_before[i];
    term.arguments.push_back(State(b, PhaseEnd::kStart, i));
    term.row_scales.push_back(1.0 / StateScale(*phases_[b], i));
  }
  int column = nx;
  for (int j : jump_indices) {
    const JumpRecord& record = jumps_[j];
    for (size_t c = 0; c < record.jump.components.size(); ++c, ++column) {
      matrix[record.jump.components[c] * inputs + column] = -1.0;
      term.arguments.push_back(Global(record.first_global + static_cast<int>(c)));
    }
  }
  term.function =
      std::make_shared<AffineEndpointFunction>(inputs, std::move(matrix), std::move(offset));
  term.bounds = Bounds::Fixed(std::vector<double>(nx, 0.0));
  linkages_.push_back({-1, b, std::move(state_before), what, jump_indices,
                       static_cast<int>(terms_.size()), true});
  terms_.push_back(std::move(term));
  AddJumpCosts(jump_indices);
  return linkage;
}

int MultiPhaseProblem::AddLinkage(const PhaseRef& from, const PhaseRef& to,
                                  std::shared_ptr<const EndpointFunction> function,
                                  const LinkageDimensions& d, Bounds bounds,
                                  std::vector<Jump> jumps, std::vector<int> statics,
                                  std::vector<double> row_scales) {
  const int a = PhaseIndex(from, "linkage from");
  const int b = PhaseIndex(to, "linkage to");
  const std::string what = "linkage " + phase_names_[a] + " -> " + phase_names_[b];
  if (a == b) throw InvalidInput(what, "a phase linked to itself", "two different phases");
  const int nxa = phases_[a]->dimensions().states, nxb = phases_[b]->dimensions().states;
  if (d.states_before != nxa || d.states_after != nxb) {
    throw InvalidInput(what, "kDimensions states " + std::to_string(d.states_before) + " -> " +
                                 std::to_string(d.states_after),
                       "the phases' sizes " + std::to_string(nxa) + " -> " + std::to_string(nxb));
  }
  CheckEndpointTerm(statics, d.statics, bounds, row_scales, d.constraints, what);
  const int linkage = static_cast<int>(linkages_.size());
  const std::vector<int> jump_indices = AddJumps(std::move(jumps), linkage, b, what);
  int components = 0;
  for (int j : jump_indices) components += static_cast<int>(jumps_[j].jump.components.size());
  if (components != d.jumps) {
    throw InvalidInput(what + " jumps", std::to_string(components) + " components",
                       std::to_string(d.jumps) + " (as its kDimensions.jumps declares)");
  }
  EndpointTerm term;
  term.kind = EndpointTerm::Kind::kLinkage;
  term.name = what;
  term.function = std::move(function);
  term.arguments.push_back(Time(a, PhaseEnd::kEnd));
  for (int i = 0; i < nxa; ++i) term.arguments.push_back(State(a, PhaseEnd::kEnd, i));
  term.arguments.push_back(Time(b, PhaseEnd::kStart));
  for (int i = 0; i < nxb; ++i) term.arguments.push_back(State(b, PhaseEnd::kStart, i));
  for (int s : statics) term.arguments.push_back(Global(static_globals_[s]));
  for (int j : jump_indices) {
    for (size_t c = 0; c < jumps_[j].jump.components.size(); ++c) {
      term.arguments.push_back(Global(jumps_[j].first_global + static_cast<int>(c)));
    }
  }
  term.bounds = std::move(bounds);
  term.row_scales = std::move(row_scales);
  linkages_.push_back({a, b, {}, what, jump_indices, static_cast<int>(terms_.size()), false});
  terms_.push_back(std::move(term));
  AddJumpCosts(jump_indices);
  return linkage;
}

void MultiPhaseProblem::AddEventFunction(const PhaseRef& phase, PhaseEnd end,
                                         std::shared_ptr<const EndpointFunction> function,
                                         const EventDimensions& d, Bounds bounds,
                                         std::vector<int> statics,
                                         std::vector<double> row_scales) {
  const int k = PhaseIndex(phase, "event");
  const std::string what = std::string("event at the ") +
                           (end == PhaseEnd::kStart ? "start" : "end") + " of " + phase_names_[k];
  const int nx = phases_[k]->dimensions().states;
  if (d.states != nx) {
    throw InvalidInput(what, "kDimensions states " + std::to_string(d.states),
                       "the phase's " + std::to_string(nx) + " states");
  }
  CheckEndpointTerm(statics, d.statics, bounds, row_scales, d.constraints, what);
  EndpointTerm term;
  term.kind = EndpointTerm::Kind::kEvent;
  term.name = what;
  term.function = std::move(function);
  term.arguments.push_back(Time(k, end));
  for (int i = 0; i < nx; ++i) term.arguments.push_back(State(k, end, i));
  for (int s : statics) term.arguments.push_back(Global(static_globals_[s]));
  term.bounds = std::move(bounds);
  term.row_scales = std::move(row_scales);
  terms_.push_back(std::move(term));
}

void MultiPhaseProblem::Validate() const {
  if (phases_.empty()) throw InvalidInput("phases", "none", "at least one phase");
  if (!(objective_scale > 0.0) || !std::isfinite(objective_scale)) {
    throw InvalidInput("objective_scale", FormatNumber(objective_scale), "a finite number > 0");
  }
  if (reference && !std::isfinite(reference->objective)) {
    throw InvalidInput("reference", FormatNumber(reference->objective), "a finite number");
  }
}

std::shared_ptr<const MultiPhaseProblem> OnePhaseProblem(std::shared_ptr<const Problem> phase) {
  if (!phase) throw InvalidInput("problem", "none", "a problem");
  auto problem = std::make_shared<MultiPhaseProblem>();
  problem->SetIdentity(phase->name(), phase->parameters());
  problem->reference = phase->setup().reference;
  problem->objective_scale = phase->setup().scales.objective;
  const std::string name = phase->name();
  problem->AddPhase(name, std::move(phase));
  return problem;
}

}  // namespace ocplab
