// tvsolve's public API in one include: what a program outside the tree needs to define a
// problem, choose a rule and a backend, run it and write what it computed.
//
// What is stable. Everything under include/tvsolve/ is installed and is the API; the
// implementation headers the tree shares among its layers live in internal/tvsolve/ and are
// never installed (docs/library.md, "What is installed"). Within 0.x a minor release may
// change the API; the soname carries the minor version so a program never loads a library
// it was not built against. The parts, from the most to the least settled:
//   - problem.hpp, linear_problem.hpp, sparse_linear_problem.hpp: the problem seam
//     (f, J, ∂f/∂t at one sample), and the linear systems built on it;
//   - stepper.hpp, steppers/rules.hpp: the update rules (NRI, ZNN, MNI, NSN, …) and the
//     seam for a rule of one's own; pseudo_inverse.hpp: the backend seam;
//   - simulate.hpp, run_spec.hpp: one run, sample by sample, and a run named by text;
//   - plugins.hpp, registry.hpp, schema.hpp, builtin.hpp: plugin sets and declared settings;
//   - experiment.hpp, run_description.hpp, checkpoint.hpp: a run description and its formats;
//   - report/csv_trace.hpp, report/summary_json.hpp: a run's trace and summary as files.
// Included by name, not from here, since they are heavier or optional: the backends
// (backends/dense.hpp, sparse.hpp, suitesparse.hpp, petsc.hpp), the built-in problems
// (problems/…), Ceres' autodiff problems and stepper (autodiff.hpp, solvers/ceres.hpp),
// TOML files (experiment_file.hpp), and the studies and reproductions (experiments/…).
#pragma once

#include "tvsolve/builtin.hpp"
#include "tvsolve/checkpoint.hpp"
#include "tvsolve/experiment.hpp"
#include "tvsolve/linear_problem.hpp"
#include "tvsolve/plugin_loader.hpp"
#include "tvsolve/plugins.hpp"
#include "tvsolve/problem.hpp"
#include "tvsolve/pseudo_inverse.hpp"
#include "tvsolve/registry.hpp"
#include "tvsolve/report/csv_trace.hpp"
#include "tvsolve/report/summary_json.hpp"
#include "tvsolve/run_description.hpp"
#include "tvsolve/run_spec.hpp"
#include "tvsolve/schema.hpp"
#include "tvsolve/simulate.hpp"
#include "tvsolve/sparse_linear_problem.hpp"
#include "tvsolve/stepper.hpp"
#include "tvsolve/steppers/rules.hpp"
#include "tvsolve/version.hpp"
