// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkDelPSCMesher
 * @brief   DelPSC: Delaunay meshing of a piecewise smooth complex given as a polygonal model.
 *
 * The input (polygons and strips, triangulated) is read as a piecewise smooth complex:
 * 1-faces are chains of sharp edges (normals differing by more than FeatureAngle, the
 * vtkFeatureEdges convention), boundary edges and non-manifold edges, and the edges between
 * different values of the optional cell array named by PatchIdArrayName; 0-faces are where
 * they end, meet, branch or turn sharply; 2-faces are the patches they separate.
 *
 * Protect(D, Lambda) covers the 1-faces with protecting balls (conditions C1-C3 of the
 * paper), which become weighted points. Mesh2Complex refines the weighted Delaunay
 * triangulation by the disk condition (D1-D4 at every vertex: restricted triangles of each
 * patch form a disk around it, with the vertex on the disk's boundary exactly when it is on
 * a curve; no triangle joins points of a curve that are not adjacent on it, or leaves the
 * patch) and by the size bound Lambda, refining protecting balls or inserting furthest
 * points as the paper's step 2 says, until nothing changes or MaxNumberOfPoints is reached.
 *
 * Lambda = 0 (default): 5% of the model's smallest dimension (its minimum width), as in
 * the paper's experiments. All lengths are derived from the data: the output does not depend
 * on the position, orientation or scale of the input.
 *
 * Output port 0: the mesh, cell data PatchId, point data Normals, FaceDimension (0 corner,
 * 1 curve, 2 patch) and FaceId (index of that corner, curve or patch). Field data: Lambda,
 * DiskConditionViolations, PointCapReached, ClosedManifold, EulerCharacteristic, the counts
 * of corners, curves and patches and of the paper's step-2 operations.
 * Port 1: the protected feature curves as polylines through the ball centers (cell data
 * CurveId). Port 2: the protecting balls (points with Radius, FaceDimension, FaceId; one
 * vertex cell each).
 *
 * @warning The input is welded first: only the points its polygons use count (an unused
 * point anywhere is ignored), points of equal coordinates are one (VTK's sources repeat
 * their faces' corners). The PatchIdArrayName array must be numeric, of one component and
 * one value per cell, without NaN; a polygon must name existing points; numeric parameters
 * refuse NaN and infinities (Filters/BadInput.md).
 */

#ifndef vtkDelPSCMesher_h
#define vtkDelPSCMesher_h

#include "FaithfulFiltersModule.h" // For export macro
#include "vtkFaithfulSetGet.h"       // For vtkFaithfulSetClampMacro
#include "vtkPolyDataAlgorithm.h"

class FAITHFULFILTERS_EXPORT vtkDelPSCMesher : public vtkPolyDataAlgorithm
{
public:
  static vtkDelPSCMesher* New();
  vtkTypeMacro(vtkDelPSCMesher, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Angle in degrees between facet normals above which an edge is sharp. Default 30. */
  vtkFaithfulSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /**
   * The input scale: the largest protecting ball and triangle size, in input units.
   * 0 (default) = 5% of the model's smallest dimension.
   */
  vtkFaithfulSetClampMacro(Lambda, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Lambda, double);
  ///@}

  ///@{
  /** Refinement stops at this many points and says so. Default 500000. */
  vtkFaithfulSetClampMacro(MaxNumberOfPoints, vtkIdType, 16, VTK_ID_MAX);
  vtkGetMacro(MaxNumberOfPoints, vtkIdType);
  ///@}

  ///@{
  /**
   * Name of a cell array of the input whose values give patches (edges between different
   * values become feature curves). Empty (default) = none.
   */
  vtkSetStringMacro(PatchIdArrayName);
  vtkGetStringMacro(PatchIdArrayName);
  ///@}

  ///@{
  /**
   * Step 2(a) compares the largest triangle size with the largest protecting ball over the
   * whole mesh, as the paper states it (On), or around the failing vertex (Off, default:
   * the same rule where the violation is, without refining the whole model for it).
   */
  vtkSetMacro(GlobalDiskRefinement, bool);
  vtkGetMacro(GlobalDiskRefinement, bool);
  vtkBooleanMacro(GlobalDiskRefinement, bool);
  ///@}

  /** Lambda used by the last execution. */
  vtkGetMacro(UsedLambda, double);

protected:
  vtkDelPSCMesher();
  ~vtkDelPSCMesher() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double FeatureAngle = 30.0;
  double Lambda = 0.0;
  vtkIdType MaxNumberOfPoints = 500000;
  char* PatchIdArrayName = nullptr;
  bool GlobalDiskRefinement = false;
  double UsedLambda = 0.0;

private:
  vtkDelPSCMesher(const vtkDelPSCMesher&) = delete;
  void operator=(const vtkDelPSCMesher&) = delete;
};

#endif
