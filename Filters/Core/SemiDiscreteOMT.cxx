// SPDX-License-Identifier: GPL-3.0-or-later
#include "SemiDiscreteOMT.h"

#include "SparseSolver.h"
#include "Threads.h"
#include "TriangleMesh.h"

#include <Eigen/SparseCore>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <thread>
#include <vector>

namespace omtparam
{

namespace
{
/// Hessian of the energy in the heights (eq. 14), lower triangle only:
/// off-diagonal -|e_ij| / |y_i - y_j|, diagonal the sum of their magnitudes.
Eigen::SparseMatrix<double> AssembleHessian(
  const Eigen::MatrixXd& sites, const DiskPowerDiagram& diagram)
{
  const Eigen::Index n = sites.rows();
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(static_cast<std::size_t>(diagram.Edges.rows() + n));
  Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(n);
  for (Eigen::Index e = 0; e < diagram.Edges.rows(); ++e)
  {
    const int i = diagram.Edges(e, 0), j = diagram.Edges(e, 1);
    const double value = diagram.EdgeLengths(e) / (sites.row(i) - sites.row(j)).norm();
    triplets.emplace_back(std::max(i, j), std::min(i, j), -value);
    diagonal(i) += value;
    diagonal(j) += value;
  }
  for (Eigen::Index i = 0; i < n; ++i)
  {
    triplets.emplace_back(static_cast<int>(i), static_cast<int>(i), diagonal(i));
  }
  Eigen::SparseMatrix<double> H(n, n);
  H.setFromTriplets(triplets.begin(), triplets.end());
  return H;
}

/// (high, low) + delta as a normalised double-double (high', low') (Knuth's TwoSum).
void AddDoubleDouble(const Eigen::VectorXd& high, const Eigen::VectorXd& low,
  const Eigen::VectorXd& delta, Eigen::VectorXd* sumHigh, Eigen::VectorXd* sumLow)
{
  const Eigen::Index n = high.size();
  sumHigh->resize(n);
  sumLow->resize(n);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    const double a = high(i), b = delta(i);
    const double s = a + b;
    const double bb = s - a;
    const double err = (a - (s - bb)) + (b - bb);
    const double t = low(i) + err;
    const double h = s + t; // fast renormalisation: |s| >= |t| up to rounding
    (*sumHigh)(i) = h;
    (*sumLow)(i) = t - (h - s);
  }
}

/// Below this share of its target a cell counts as compressed, above its
/// inverse as swollen (NewtonRightHandSide).
constexpr double CompressedCellRatio = 0.05;
/// While some cell is swollen, the cells above this multiple of their target
/// aim at the geometric mean (NewtonRightHandSide).
constexpr double SwollenCellRatio = 2.0;

/// Right-hand side of the Newton system H dh = rhs, given the cell areas and
/// their targets (both #S); whether it is the plain residual is returned in
/// *plain. While some cell has less than CompressedCellRatio of its target
/// (the start from a compressed conformal map), each cell below its target
/// aims at the geometric mean instead: rhs_i = 2 (sqrt(A_i nu_i) - A_i), the
/// Newton step of sqrt(A_i) - sqrt(nu_i). A compressed cell grows as the
/// square of the distance its edges move, and that distance is linear in the
/// heights, so the plain step overshoots it by about nu_i / A_i and the
/// damping has to shorten the whole step that much; for the square root the
/// growth is linear. Likewise, while some cell has more than 1 /
/// CompressedCellRatio of its target (the cells of vertices whose faces are
/// slivers in 3-D: colon_splenic starts at 108 times), each cell above
/// SwollenCellRatio times its target aims at the geometric mean: the plain
/// step emptied such cells, and the damping halved every step until they
/// were within a factor 20 (colon_splenic: 10 -> 9 Newton steps, colon_caecum
/// 12 -> 10, face_alex_3holes 8 -> 7, aphrodite_disk 20 -> 19; the other
/// real meshes the same). The cells left plain are scaled so that rhs sums to
/// zero as the rows of H do (the pinned cell would take the difference
/// otherwise). rhs_i has the sign of nu_i - A_i for every cell, so the step
/// still lowers ||A - nu||.
Eigen::VectorXd NewtonRightHandSide(
  const Eigen::VectorXd& areas, const Eigen::VectorXd& targets, bool* plain)
{
  Eigen::VectorXd rhs = targets - areas;
  const Eigen::ArrayXd ratio = areas.array() / targets.array();
  const bool compressed = ratio.minCoeff() < CompressedCellRatio;
  const bool swollen = ratio.maxCoeff() > 1.0 / CompressedCellRatio;
  *plain = !compressed && !swollen;
  if (*plain)
  {
    return rhs;
  }
  auto geometricMean = [&](Eigen::Index i)
  { return 2.0 * (std::sqrt(areas(i) * targets(i)) - areas(i)); };
  double growth = 0.0, shrinkage = 0.0;
  for (Eigen::Index i = 0; i < rhs.size(); ++i)
  {
    if (rhs(i) > 0.0)
    {
      rhs(i) = compressed ? geometricMean(i) : rhs(i);
      growth += rhs(i);
    }
    else
    {
      rhs(i) = swollen && ratio(i) > SwollenCellRatio ? geometricMean(i) : rhs(i);
      shrinkage -= rhs(i);
    }
  }
  if (shrinkage > 0.0)
  {
    for (Eigen::Index i = 0; i < rhs.size(); ++i)
    {
      rhs(i) *= rhs(i) < 0.0 ? growth / shrinkage : 1.0;
    }
  }
  return rhs;
}

double MaxRelativeError(const Eigen::VectorXd& areas, const Eigen::VectorXd& targets)
{
  return ((areas - targets).array().abs() / targets.array()).maxCoeff();
}

std::string Format(double value)
{
  std::ostringstream stream;
  stream.precision(3);
  stream << value;
  return stream.str();
}
} // namespace

Status SolveSemiDiscreteOMTOnDisk(const Eigen::MatrixXd& sites, const Eigen::VectorXd& targetAreas,
  const OMTOptions& options, OMTResult* result)
{
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&start]()
  { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  if (result == nullptr)
  {
    return Status(StatusCode::InvalidParameter, "SolveSemiDiscreteOMTOnDisk: null result");
  }
  const Eigen::Index n = sites.rows();
  if (n == 0 || sites.cols() != 2 || targetAreas.size() != n)
  {
    return Status(StatusCode::InvalidParameter,
      "OMT: expected #S > 0 sites as a #S by 2 matrix and #S target areas");
  }
  if (!sites.allFinite() || !targetAreas.allFinite())
  {
    return Status(StatusCode::InvalidParameter, "OMT: non-finite site position or target area");
  }
  if (!(options.Tolerance > 0.0) || options.MaximumIterations < 0)
  {
    return Status(StatusCode::InvalidParameter,
      "OMT: the tolerance must be positive and the iteration limit non-negative");
  }
  const double radius = sites.rowwise().norm().maxCoeff();
  if (radius > 1.0 + 1e-9)
  {
    return Status(StatusCode::InvalidParameter,
      "OMT: a site lies outside the unit disk (|y| = " + Format(radius) + ")");
  }
  const Eigen::Index nonPositive = (targetAreas.array() <= 0.0).count();
  if (nonPositive > 0)
  {
    return Status(StatusCode::InvalidParameter,
      "OMT: " + std::to_string(nonPositive) + " target areas are not positive");
  }
  const double total = targetAreas.sum();
  if (std::abs(total - Pi) > 1e-9 * Pi)
  {
    return Status(StatusCode::InvalidParameter,
      "OMT: the target areas sum to " + Format(total) + " instead of pi; normalise them");
  }

  // Weights w_i = |y_i|^2 + 2 h_i; w = 0 is the Voronoi start h_i = -|y_i|^2 / 2.
  // The weights are kept as double-double numbers (weights + weightsLow): the
  // cells of sites 1e-11 apart depend on w_i - w_j to far more digits than a
  // double w ~ 0.1 carries (PowerDiagramDisk.h).
  Eigen::VectorXd weights = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd weightsLow = Eigen::VectorXd::Zero(n);
  // The sites never move: every diagram inserts them in the same order.
  const std::vector<int> insertionOrder = PowerDiagramInsertionOrder(sites);
  DiskPowerDiagram diagram;
  Status status = ComputeDiskPowerDiagram(
    sites, weights, weightsLow, &diagram, options.NumberOfThreads, false, &insertionOrder);
  if (!status.Ok())
  {
    return status;
  }
  const Eigen::Index emptyAtStart = (diagram.CellAreas.array() <= 0.0).count();
  if (emptyAtStart > 0)
  {
    return Status(StatusCode::InvalidParameter,
      "OMT: " + std::to_string(emptyAtStart) +
        " sites coincide with another site (duplicate positions); merge them first");
  }
  const double epsilon = 0.5 * std::min(targetAreas.minCoeff(), diagram.CellAreas.minCoeff());

  auto finish = [&](int iterations, double error)
  {
    result->Heights = 0.5 * ((weights - sites.rowwise().squaredNorm()) + weightsLow);
    result->Heights.array() -= result->Heights.dot(targetAreas) / total;
    result->CellAreas = diagram.CellAreas;
    result->CellCentroids = diagram.CellCentroids;
    result->Diagram = std::move(diagram);
    result->Iterations = iterations;
    result->MaxRelativeAreaError = error;
    result->Seconds = elapsed();
  };

  Eigen::Index pinned;
  targetAreas.maxCoeff(&pinned);
  SparseCholeskySolver solver;
  solver.SetPinned({ static_cast<int>(pinned) });
  result->StepHalvings = 0;

  double error = MaxRelativeError(diagram.CellAreas, targetAreas);
  double residual = (diagram.CellAreas - targetAreas).norm();
  const double initialError = std::max(error, options.Tolerance * 1.0000001);
  int iteration = 0;
  double lastStep = 1.0;
  int trialsLastStep = 2; // trial steps of the last Newton step (2: speculate from the start)
  // The line search's coarse exponents after the first four: down by 8 to the lowest, 60.
  constexpr int LowestExponent = 60;
  std::vector<int> coarseExponents;
  for (int exponent = 11; exponent <= LowestExponent + 7; exponent += 8)
  {
    coarseExponents.push_back(std::min(exponent, LowestExponent));
  }
  // One trial step: its weights, diagram and verdict. It reads only what
  // the Newton step fixed, so two can be computed at once. The trials, the
  // best one and their workspaces live across the Newton steps, so that the
  // diagrams' buffers are reused rather than allocated again.
  struct Trial
  {
    DiskPowerDiagram Diagram;
    Eigen::VectorXd Weights, WeightsLow;
    Status Outcome = Status::Success();
    bool Accepted = false;
    double Residual = 0.0;
    PowerDiagramWorkspace Workspace;
  };
  Trial trials[2];
  DiskPowerDiagram best;
  Eigen::VectorXd bestWeights, bestWeightsLow;
  for (; error >= options.Tolerance; ++iteration)
  {
    if (iteration >= options.MaximumIterations)
    {
      finish(iteration, error);
      return Status(StatusCode::NotConverged,
        "OMT did not converge in " + std::to_string(iteration) +
          " Newton steps: largest relative cell-area error " + Format(error) + " (tolerance " +
          Format(options.Tolerance) + "); raise MaximumIterations or the tolerance");
    }
    if (options.Progress)
    {
      const double fraction =
        std::log(initialError / error) / std::log(initialError / options.Tolerance);
      if (!options.Progress(std::min(1.0, std::max(0.0, fraction))))
      {
        finish(iteration, error);
        return Status(StatusCode::Aborted, "OMT aborted by the caller");
      }
    }

    // Newton direction in the heights: H dh = nu - A, or the right-hand side
    // for compressed cells (NewtonRightHandSide).
    status = solver.Factorize(AssembleHessian(sites, diagram));
    if (!status.Ok())
    {
      finish(iteration, error);
      return Status(StatusCode::NumericalFailure,
        "OMT: the Hessian factorization failed at Newton step " + std::to_string(iteration) + " (" +
          status.Message + ")");
    }
    bool plain = true;
    Eigen::VectorXd rhs = NewtonRightHandSide(diagram.CellAreas, targetAreas, &plain);
    Eigen::VectorXd direction = solver.Solve(rhs).col(0);

    // Damping (KMT 2019): a step t is accepted when no cell falls below
    // epsilon and the residual decreases by the factor (1 - t/2); for the
    // right-hand side of compressed cells, to ||r + (t/2) rhs|| (r = A - nu),
    // half the decrease its linear model predicts, which is KMT's test for
    // rhs = -r. The first
    // trial is 4x the last accepted step (capped at 1): in the early phase of
    // clustered sites the accepted steps grow from ~1e-17 by about that
    // factor per Newton step (first trials of 16x and 64x cost more rejected
    // diagrams than they saved steps: amoeba_annulus, colon_descending,
    // hand_disk, aphrodite_disk). Three halvings follow; if they fail, the
    // step is searched on its exponent: down by 2^-8 until accepted, then
    // searched back up to within a factor 2 of a rejected one, at a third and
    // two thirds of the interval at a time (a pair of trials on two threads
    // narrows it as far as two bisections: amoeba_annulus' first step
    // 19..27 in two rounds instead of three). That finds the step of plain
    // halving (when acceptance is monotone in t) in ~10 diagrams instead of
    // up to 57, the first step from a compressed conformal map
    // (amoeba_annulus: 56 halvings).
    const double first = std::min(1.0, 4.0 * lastStep);
    const Eigen::VectorXd areaResidual = diagram.CellAreas - targetAreas;
    auto evaluate = [&](int exponent, int threads, Trial& trial)
    {
      trial.Accepted = false;
      try
      {
        const double step = std::ldexp(first, -exponent);
        AddDoubleDouble(
          weights, weightsLow, 2.0 * step * direction, &trial.Weights, &trial.WeightsLow);
        // Any empty cell rejects the step, so the diagram may stop as soon as
        // it finds one (most rejected trials: exterior-loop cells pushed out
        // of the disk). Its triangulation is the current diagram's, flipped
        // to the trial's weights: rebuilding it with CGAL was ~57 % of the
        // transport's CPU time on amoeba_annulus (0.23 of 0.40 s, 57
        // diagrams), and the flips have not stalled on any real mesh.
        trial.Outcome = ComputeDiskPowerDiagram(sites, trial.Weights, trial.WeightsLow,
          &trial.Diagram, threads, true, &insertionOrder, &trial.Workspace, &diagram);
        if (!trial.Outcome.Ok() || !trial.Diagram.Complete)
        {
          return;
        }
        trial.Residual = (trial.Diagram.CellAreas - targetAreas).norm();
        // The l2 test of KMT is blind to cells far smaller than the largest
        // ones: once the big cells sit at their rounding floor (||A - nu|| ~
        // 1e-14) it rejects steps that still fix cells of 1e-10 of pi. The
        // same sufficient decrease of the largest relative error is accepted too.
        const double allowed =
          plain ? (1.0 - 0.5 * step) * residual : (areaResidual + 0.5 * step * rhs).norm();
        const bool decreases = trial.Residual <= allowed ||
          MaxRelativeError(trial.Diagram.CellAreas, targetAreas) <= (1.0 - 0.5 * step) * error;
        trial.Accepted = trial.Diagram.CellAreas.minCoeff() >= epsilon && decreases;
      }
      catch (const std::exception& exception)
      {
        trial.Outcome = Status(StatusCode::NumericalFailure,
          std::string("OMT: the power diagram of a trial step failed (") + exception.what() + ")");
      }
    };
    double bestResidual = 0.0;
    int rejected = -1;
    int trialsThisStep = 0;
    // The exponents in order up to the first accepted one, which it returns
    // (-1: none; the rejected ones set rejected). Where the last
    // Newton step needed more than one trial, two are computed at once, on
    // two threads (the second is wasted when the first is accepted): the
    // regular triangulation of each runs on one core. The outcome is that
    // of one trial at a time.
    const bool speculate =
      options.NumberOfThreads != 1 && HardwareThreads() > 1 && trialsLastStep > 1;
    auto firstAccepted = [&](const std::vector<int>& exponents)
    {
      int accepted = -1;
      for (std::size_t k = 0; k < exponents.size() && accepted < 0 && status.Ok();)
      {
        const bool pair = speculate && k + 1 < exponents.size();
        if (pair)
        {
          RunPair(
            true, [&]() { evaluate(exponents[k], 1, trials[0]); },
            [&]() { evaluate(exponents[k + 1], 1, trials[1]); });
        }
        else
        {
          evaluate(exponents[k], options.NumberOfThreads, trials[0]);
        }
        for (int j = 0; j < (pair ? 2 : 1) && accepted < 0 && status.Ok(); ++j, ++k)
        {
          Trial& trial = trials[j];
          ++trialsThisStep;
          if (!trial.Outcome.Ok())
          {
            status = trial.Outcome;
          }
          else if (trial.Accepted)
          {
            accepted = exponents[k];
            std::swap(best, trial.Diagram);
            bestWeights.swap(trial.Weights);
            bestWeightsLow.swap(trial.WeightsLow);
            bestResidual = trial.Residual;
          }
          else
          {
            rejected = exponents[k];
            ++result->StepHalvings;
          }
        }
      }
      return accepted;
    };
    auto search = [&]()
    {
      rejected = -1;
      int accepted = firstAccepted({ 0, 1, 2, 3 });
      if (accepted < 0)
      {
        accepted = firstAccepted(coarseExponents);
      }
      while (accepted > rejected + 1 && status.Ok())
      {
        const int gap = accepted - rejected;
        const int found =
          firstAccepted(gap >= 3 ? std::vector<int>{ rejected + gap / 3, rejected + (2 * gap) / 3 }
                                 : std::vector<int>{ rejected + 1 });
        accepted = found >= 0 ? found : accepted;
      }
      return accepted;
    };
    int accepted = search();
    if (accepted < 0 && !plain && status.Ok())
    {
      // The plain direction, whose damped steps converge globally (KMT).
      plain = true;
      rhs = -areaResidual;
      direction = solver.Solve(rhs).col(0);
      accepted = search();
    }
    if (!status.Ok())
    {
      return status;
    }
    if (accepted < 0)
    {
      finish(iteration, error);
      return Status(StatusCode::NumericalFailure,
        "OMT: the damped Newton line search failed at step " + std::to_string(iteration) +
          " (largest relative cell-area error " + Format(error) + ")");
    }
    residual = bestResidual;
    trialsLastStep = trialsThisStep;
    lastStep = std::ldexp(first, -accepted);
    weights.swap(bestWeights);
    weightsLow.swap(bestWeightsLow);
    std::swap(diagram, best);
    error = MaxRelativeError(diagram.CellAreas, targetAreas);
  }
  if (options.Progress)
  {
    options.Progress(1.0);
  }
  finish(iteration, error);
  return Status::Success();
}

} // namespace omtparam
