// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkNoisyCurveReconstruction
 * @brief   Closed curves from noisy planar samples (Poon's thesis, chapters 2-3).
 *
 * Every input point is a noisy sample of one of several disjoint smooth closed curves
 * lying in a plane. A centre point is estimated from three neighbourhoods (initial
 * disk, coarse disk grown with its minimum-width strip, refined rectangle rotated within
 * MaxTiltAngle of the strip normal): the first two for every sample, the refined one
 * where the pruning needs it (for every sample with EstimateAllCenters on); centre points
 * are pruned by decreasing width with the width^(1/3) rule and NN-crust joins the
 * survivors.
 *
 * Lengths are measured in units of the minimum local feature size, FeatureSize
 * (0 = estimate it from the data: see README). The output does not depend on the
 * position, orientation or scale of the input.
 *
 * Input: any vtkPointSet whose points lie in a plane (z = 0 or any other plane). Samples
 * isolated from the rest by over two orders of magnitude (a stray point at 1e30) are left
 * out before the plane is fitted, with a warning and field data FarOutliers
 * (Filters/BadInput.md).
 * Output port 0: one polyline per reconstructed curve through the selected centre
 * points; a closed curve repeats its first point id. Cell data CurveId, Closed; point
 * data SourceSampleId. Field data FeatureSize, FeatureSizeEstimated, NotConverged,
 * Junctions, OpenChains, FarOutliers. An empty port 0 comes with a warning that says why.
 * Output port 1: the refined centre points (one vertex each; every sample's with
 * EstimateAllCenters on) with arrays Width, Height, InitialRadius, CoarseRadius,
 * CoarseWidth, Normals, Tangent, Selected, CoarseConverged, SourceSampleId, CurveId
 * (-1 for a centre not selected).
 * Output port 2 (EstimateAllCenters on; empty otherwise): the densified curves: the same
 * polylines with every unselected centre point inserted along the edge its sample
 * belongs to (same topology).
 *
 * By default (EstimateAllCenters off) refined(s) is computed only where the pruning
 * needs it: port 0 is the thesis's, bit for bit, in 35-70% of the time of a centre for
 * every sample (10^6 samples in ~4 s on two cores at noise 0.005).
 *
 * @warning A numeric parameter set to NaN or an infinity is refused (an error, the value
 * unchanged); a finite value outside its range is clamped.
 */
#ifndef vtkNoisyCurveReconstruction_h
#define vtkNoisyCurveReconstruction_h

#include "FaithfulFiltersModule.h" // For export macro
#include "vtkFaithfulSetGet.h"       // For vtkFaithfulSetClampMacro
#include "vtkPolyDataAlgorithm.h"

class FAITHFULFILTERS_EXPORT vtkNoisyCurveReconstruction : public vtkPolyDataAlgorithm
{
public:
  static vtkNoisyCurveReconstruction* New();
  vtkTypeMacro(vtkNoisyCurveReconstruction, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The length unit of the theory, the minimum local feature size, in input units.
   * 0 (default) estimates it from the data; GetUsedFeatureSize() tells the value used.
   */
  vtkFaithfulSetClampMacro(FeatureSize, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(FeatureSize, double);
  ///@}

  ///@{
  /**
   * initial(s) is sized by the ln^(1+Omega) n nearest samples (thesis: any Omega > 0).
   * Default 1, chosen by measurement (README: smallest vertex error at n = 1e5).
   */
  vtkFaithfulSetClampMacro(Omega, double, 0.01, 4.0);
  vtkGetMacro(Omega, double);
  ///@}

  ///@{
  /**
   * coarse(s) grows until radius >= Rho * width of its minimum-width strip.
   * Default 5 (the thesis requires Rho >= 5).
   */
  vtkFaithfulSetClampMacro(Rho, double, 1.0, 1000.0);
  vtkGetMacro(Rho, double);
  ///@}

  ///@{
  /** Ratio between successive radii while coarse(s) grows. Default 1.25. */
  vtkFaithfulSetClampMacro(CoarseGrowthFactor, double, 1.01, 4.0);
  vtkGetMacro(CoarseGrowthFactor, double);
  ///@}

  ///@{
  /**
   * Largest radius of coarse(s), in feature-size units. When the Rho rule is not met
   * below it (noise too large for Rho) the radius with the best radius/width ratio is
   * used and the centre point is flagged CoarseConverged = 0. Default 1.
   */
  vtkFaithfulSetClampMacro(MaxCoarseRadius, double, 0.01, 100.0);
  vtkGetMacro(MaxCoarseRadius, double);
  ///@}

  ///@{
  /** Tilt range of refined(s) around the strip normal, degrees. Default 18 (pi/10). */
  vtkFaithfulSetClampMacro(MaxTiltAngle, double, 0.0, 45.0);
  vtkGetMacro(MaxTiltAngle, double);
  ///@}

  ///@{
  /** Pruning radius = width^PruningExponent in feature-size units. Default 1/3. */
  vtkFaithfulSetClampMacro(PruningExponent, double, 0.05, 1.0);
  vtkGetMacro(PruningExponent, double);
  ///@}

  ///@{
  /** Rounds of the feature-size estimate when FeatureSize is 0. Default 3. */
  vtkFaithfulSetClampMacro(FeatureSizeIterations, int, 1, 10);
  vtkGetMacro(FeatureSizeIterations, int);
  ///@}

  ///@{
  /**
   * Largest distance from the fitted plane, relative to the bounding-box diagonal, for
   * the input to count as planar. Default 1e-6.
   */
  vtkFaithfulSetClampMacro(PlanarityTolerance, double, 0.0, 1.0);
  vtkGetMacro(PlanarityTolerance, double);
  ///@}

  ///@{
  /**
   * On (the thesis): the centre point of every sample (port 1) and the densified
   * curves (port 2). Off (default): refined(s) only for the selected samples and for
   * those whose centre may lie on either side of a selected centre's pruning circle (a
   * bound from coarse(s) decides the others): the same curves on port 0, bit for bit,
   * 1.5-2.8x faster at 1e5-1e6 samples (README); port 1 holds the refined centres only,
   * port 2 is empty.
   */
  vtkSetMacro(EstimateAllCenters, bool);
  vtkGetMacro(EstimateAllCenters, bool);
  vtkBooleanMacro(EstimateAllCenters, bool);
  ///@}

  ///@{
  /** Threads for the per-sample estimation (0 = all cores). Default 0. */
  vtkFaithfulSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  /** Feature size used by the last execution (estimated or given). */
  vtkGetMacro(UsedFeatureSize, double);

  /** Fewest samples the filter accepts. */
  static constexpr int MinimumNumberOfSamples = 8;

protected:
  vtkNoisyCurveReconstruction();
  ~vtkNoisyCurveReconstruction() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double FeatureSize = 0.0;
  double Omega = 1.0;
  double Rho = 5.0;
  double CoarseGrowthFactor = 1.25;
  double MaxCoarseRadius = 1.0;
  double MaxTiltAngle = 18.0;
  double PruningExponent = 1.0 / 3.0;
  int FeatureSizeIterations = 3;
  double PlanarityTolerance = 1e-6;
  bool EstimateAllCenters = false;
  int NumberOfThreads = 0;
  double UsedFeatureSize = 0.0;

private:
  vtkNoisyCurveReconstruction(const vtkNoisyCurveReconstruction&) = delete;
  void operator=(const vtkNoisyCurveReconstruction&) = delete;
};

#endif
