<?xml version="1.0"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!-- Server-manager XML of FaithfulPlugin. Defaults and ranges repeat the filters' headers
     (member initialisers, vtkSetClampMacro). -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="NoisyCurveReconstruction"
                 class="vtkNoisyCurveReconstruction"
                 label="Noisy Curve Reconstruction">
      <Documentation
          short_help="Closed curves from noisy planar samples."
          long_help="Reconstructs the closed curves sampled, with noise, by the points of a planar point set (Poon's thesis, chapters 2-3).">
        Every input point is a noisy sample of one of several disjoint smooth closed
        curves lying in a plane. A centre point is estimated from three neighbourhoods
        (initial disk, coarse disk grown with its minimum-width strip, refined rectangle
        tilted within Max Tilt Angle of the strip normal): the first two for every
        sample, the refined one where the pruning needs it (for every sample with
        Estimate All Centers on); centre
        points are pruned by decreasing width with the width^(1/3) rule, and NN-crust
        joins the survivors into polylines. Lengths are in units of the minimum local
        feature size (Feature Size; 0 estimates it). The result does not depend on the
        position, orientation or scale of the input. Output ports: Curves (one polyline
        per curve through the selected centre points, a closed curve repeating its first
        point), Center Points (the refined centre points, one vertex each, with Width,
        Height, Selected and the other per-sample arrays: every sample's with Estimate
        All Centers on), Densified Curves (with Estimate All Centers on: the same
        polylines with every unselected centre point inserted along its edge).
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Documentation
            short_help="Planar point set to reconstruct."
            long_help="Any vtkPointSet whose points lie in a plane; every point is a sample, cells are ignored.">
          The noisy samples: any point set (polydata, unstructured grid, ...) whose
          points lie in one plane (z = 0 or any other). Only the points are used; cells
          other than vertices are ignored with a warning. At least 8 distinct points.
        </Documentation>
      </InputProperty>

      <DoubleVectorProperty name="FeatureSize"
                            command="SetFeatureSize"
                            label="Feature Size"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation
            short_help="Minimum local feature size, in input units (0 = estimate)."
            long_help="The length unit of the theory, the minimum local feature size of the curves, in input units; 0 estimates it from the data.">
          The minimum local feature size of the sampled curves, in input units: every
          other length parameter is measured in this unit. 0 (default) estimates it from
          the data in Feature Size Iterations rounds; the value used is stored in the
          FeatureSize field-data array of the outputs.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Omega"
                            command="SetOmega"
                            label="Omega"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0.01" max="4"/>
        <Documentation
            short_help="Initial neighbourhood size exponent."
            long_help="The initial disk of each sample holds its ln^(1+Omega) n nearest samples (the thesis allows any Omega &gt; 0).">
          Exponent of the initial neighbourhood: the initial disk of a sample is sized by
          its ln^(1+Omega) n nearest samples, n being the number of samples. The thesis
          allows any Omega &gt; 0; 1 is chosen by measurement (see README). Default 1, range 0.01 to 4.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Rho"
                            command="SetRho"
                            label="Rho"
                            number_of_elements="1"
                            default_values="5">
        <DoubleRangeDomain name="range" min="1" max="1000"/>
        <Documentation
            short_help="Coarse disk radius to strip width ratio."
            long_help="The coarse disk grows until its radius is at least Rho times the width of its minimum-width strip (the thesis requires Rho &gt;= 5).">
          Stopping rule of the coarse neighbourhood: the coarse disk grows until its
          radius is at least Rho times the width of its minimum-width strip. The thesis
          requires Rho &gt;= 5. Default 5, range 1 to 1000.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="CoarseGrowthFactor"
                            command="SetCoarseGrowthFactor"
                            label="Coarse Growth Factor"
                            number_of_elements="1"
                            default_values="1.25"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1.01" max="4"/>
        <Documentation
            short_help="Ratio between successive coarse radii."
            long_help="Ratio between successive radii of the coarse disk while it grows.">
          Ratio between successive radii while the coarse disk grows: smaller values
          find the Rho radius more precisely, at more cost. Default 1.25, range 1.01
          to 4.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MaxCoarseRadius"
                            command="SetMaxCoarseRadius"
                            label="Max Coarse Radius"
                            number_of_elements="1"
                            default_values="1"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="100"/>
        <Documentation
            short_help="Largest coarse radius, in feature-size units."
            long_help="Largest radius of the coarse disk, in feature-size units; past it the radius with the best radius/width ratio is used and the centre point is flagged CoarseConverged = 0.">
          Largest radius of the coarse disk, in feature-size units. When the Rho rule is
          not met below it (noise too large for Rho), the radius with the best
          radius/width ratio is used and the centre point is flagged CoarseConverged = 0
          (Center Points output). Default 1, range 0.01 to 100.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MaxTiltAngle"
                            command="SetMaxTiltAngle"
                            label="Max Tilt Angle"
                            number_of_elements="1"
                            default_values="18"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="45"/>
        <Documentation
            short_help="Tilt range of the refined rectangle, degrees."
            long_help="The refined rectangle is rotated within this many degrees of the strip normal of the coarse disk.">
          Tilt range, in degrees, of the refined rectangle around the normal of the
          coarse disk's minimum-width strip. Default 18 (pi/10), range 0 to 45.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="PruningExponent"
                            command="SetPruningExponent"
                            label="Pruning Exponent"
                            number_of_elements="1"
                            default_values="0.3333333333333333">
        <DoubleRangeDomain name="range" min="0.05" max="1"/>
        <Documentation
            short_help="Pruning radius exponent: radius = width^PruningExponent."
            long_help="Centre points are pruned by decreasing width; each kept point removes the others within width^PruningExponent (feature-size units).">
          Centre points are visited by decreasing width; each kept point removes the
          others within a pruning radius of width^PruningExponent, in feature-size
          units. Default 1/3 (the thesis's rule), range 0.05 to 1.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="FeatureSizeIterations"
                         command="SetFeatureSizeIterations"
                         label="Feature Size Iterations"
                         number_of_elements="1"
                         default_values="3"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="10"/>
        <Documentation
            short_help="Rounds of the feature-size estimate."
            long_help="Rounds of the feature-size estimate, used when Feature Size is 0.">
          Number of rounds of the feature-size estimate when Feature Size is 0 (ignored
          otherwise). Default 3, range 1 to 10.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="PlanarityTolerance"
                            command="SetPlanarityTolerance"
                            label="Planarity Tolerance"
                            number_of_elements="1"
                            default_values="1e-06"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation
            short_help="Largest distance from the fitted plane, relative to the diagonal."
            long_help="Largest distance of a point from the fitted plane, relative to the bounding-box diagonal, for the input to count as planar.">
          The input counts as planar when no point is farther from the least-squares
          plane than this fraction of the bounding-box diagonal; otherwise the filter
          reports an error and produces empty outputs. Default 1e-6, range 0 to 1.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="EstimateAllCenters"
                         command="SetEstimateAllCenters"
                         label="Estimate All Centers"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation
            short_help="A centre point for every sample (the thesis) and the densified curves."
            long_help="On: the centre point of every sample (Centers output) and the densified curves. Off (default): only the centres the pruning needs; the same curves, faster.">
          Off (default): refined(s) is computed only for the selected samples and for
          those whose centre may lie on either side of a selected centre's pruning
          circle; the Curves output is the thesis's, bit for bit, 1.5 to 2.8 times faster
          than with every centre at 1e5 to 1e6 samples; Centers holds only the refined
          centres and the densified output is empty. On (the thesis): every sample's
          centre point is estimated (the Centers output) and the densified curves are
          made.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NumberOfThreads"
                         command="SetNumberOfThreads"
                         label="Number Of Threads"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1024"/>
        <Documentation
            short_help="Threads for the per-sample estimation (0 = all cores)."
            long_help="Number of threads used to estimate the centre points; 0 uses all cores.">
          Number of threads for the per-sample centre-point estimation; 0 (default) uses
          all cores. The result does not depend on it. Range 0 to 1024.
        </Documentation>
      </IntVectorProperty>

      <OutputPort index="0" name="Curves">
        <Documentation>
          One polyline per reconstructed curve through the selected centre points; a
          closed curve repeats its first point id. Cell data CurveId, Closed; point data
          SourceSampleId, Selected; field data FeatureSize, FeatureSizeEstimated,
          NotConverged, Junctions, OpenChains.
        </Documentation>
      </OutputPort>
      <OutputPort index="1" name="Center Points">
        <Documentation>
          The refined centre points (every sample's with Estimate All Centers on), one
          vertex each, with point data Width, Height, InitialRadius, CoarseRadius,
          CoarseWidth, Normals, Tangent, Selected, CoarseConverged, SourceSampleId and
          CurveId.
        </Documentation>
      </OutputPort>
      <OutputPort index="2" name="Densified Curves">
        <Documentation>
          With Estimate All Centers on (empty otherwise): the curves of the first
          output with every unselected centre point inserted along the edge its sample
          belongs to (same topology).
        </Documentation>
      </OutputPort>

      <Hints>
        <ShowInMenu category="Faithful"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="CoconeNoisySurface"
                 class="vtkCoconeNoisySurface"
                 label="Cocone Noisy Surface">
      <Documentation
          short_help="Closed surface from noisy 3D samples."
          long_help="Reconstructs the closed surface sampled, with noise, by a point set (Poon's thesis, chapters 4-5): centre points, pruning, Cocone with estimated normals, manifold extraction.">
        For each sample a centre point and a normal are estimated from an initial ball,
        a coarse ball grown with its thinnest slab, and the shortest refined cylinder
        tilted within Max Tilt Angle of the slab normal. Centres are pruned and Cocone,
        with the estimated normals in place of the poles, triangulates them; manifold
        extraction keeps the outer boundary of each component. Lengths are in units of
        the minimum local feature size (Feature Size; 0 estimates it). The result does
        not depend on the position, orientation or scale of the input.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Documentation short_help="Noisy samples of a closed surface.">
          Any point set; only its points are used. At least 4 points.
        </Documentation>
      </InputProperty>

      <DoubleVectorProperty name="FeatureSize"
                            command="SetFeatureSize"
                            label="Feature Size"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation short_help="Minimum local feature size, in input units (0 = estimate).">
          The length unit of the theory: every other length is measured in it. 0 (default) estimates it from the pole distances of a pilot reconstruction (when that unit gives no closed surface, half of it is tried and kept if closed); the value used is in the FeatureSize field data of the surface.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Omega"
                            command="SetOmega"
                            label="Omega"
                            number_of_elements="1"
                            default_values="2">
        <DoubleRangeDomain name="range" min="0.01" max="4"/>
        <Documentation short_help="Initial ball: the ln^Omega n nearest samples.">
          The thesis allows any Omega &gt; 0. Default 2 (measured).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Gamma"
                            command="SetGamma"
                            label="Gamma"
                            number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="0.01" max="1"/>
        <Documentation short_help="Coarse ball starts at r_p = radius(initial)^Gamma.">
          r_p = radius(initial(p))^Gamma in feature-size units; the refined tube has radius r_p / 4. The thesis asks Gamma &lt;= 1/8, impractical at real n; default 1/2 (measured).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Rho"
                            command="SetRho"
                            label="Rho"
                            number_of_elements="1"
                            default_values="3"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="1000"/>
        <Documentation short_help="Coarse radius to slab width ratio.">
          The coarse ball grows until its radius is at least Rho times the width of its thinnest slab. Thesis: Rho &gt;= 20; default 3 (measured).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="CoarseGrowthFactor"
                            command="SetCoarseGrowthFactor"
                            label="Coarse Growth Factor"
                            number_of_elements="1"
                            default_values="1.25"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1.01" max="4"/>
        <Documentation short_help="Ratio between successive coarse radii.">
          Thesis: 2 (doubling). Default 1.25.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MaxCoarseRadius"
                            command="SetMaxCoarseRadius"
                            label="Max Coarse Radius"
                            number_of_elements="1"
                            default_values="0.5"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="100"/>
        <Documentation short_help="Largest coarse radius, feature-size units.">
          Default 0.5.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MaxTiltAngle"
                            command="SetMaxTiltAngle"
                            label="Max Tilt Angle"
                            number_of_elements="1"
                            default_values="18"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="45"/>
        <Documentation short_help="Tilt range of the refined cylinder, degrees.">
          Thesis: pi/10 = 18 degrees.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="PruningExponent"
                            command="SetPruningExponent"
                            label="Pruning Exponent"
                            number_of_elements="1"
                            default_values="1"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.05" max="2"/>
        <Documentation short_help="Pruning radius = Pruning Scale * r_p^exponent.">
          Thesis: 1/8. Default 1 (measured).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="PruningScale"
                            command="SetPruningScale"
                            label="Pruning Scale"
                            number_of_elements="1"
                            default_values="0.3">
        <DoubleRangeDomain name="range" min="0.01" max="10"/>
        <Documentation short_help="Pruning radius factor (feature-size units).">
          Thesis: 1. Default 0.3: smaller gives a denser mesh.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="EstimateAllCenters"
                         command="SetEstimateAllCenters"
                         label="Estimate All Centers"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation short_help="Estimate every centre before pruning (the thesis).">
          Off (default): prune while estimating, one estimation per selected centre.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="CoconeAngle"
                            command="SetCoconeAngle"
                            label="Cocone Angle"
                            number_of_elements="1"
                            default_values="22.5"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="60"/>
        <Documentation short_help="Cocone theta, degrees (thesis: 22.5).">
          Half-width of the cocone band around the tangent plane.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MaxCoconeAngle"
                            command="SetMaxCoconeAngle"
                            label="Max Cocone Angle"
                            number_of_elements="1"
                            default_values="34.37746770784939"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="60"/>
        <Documentation short_help="Widest theta tried when the thesis's gives no closed manifold.">
          Beyond the thesis; a value &lt;= Cocone Angle keeps a single pass.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="SharpEdgeAngle"
                            command="SetSharpEdgeAngle"
                            label="Sharp Edge Angle"
                            number_of_elements="1"
                            default_values="270"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="180" max="360"/>
        <Documentation short_help="Gap between triangles above which an edge is sharp, degrees.">
          Manifold extraction deletes triangles at sharp edges (thesis: 270).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="TrimmingFraction"
                            command="SetTrimmingFraction"
                            label="Trimming Fraction"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" max="0.5"/>
        <Documentation short_help="Fraction of samples slabs and cylinders may leave out.">
          Beyond the thesis: 0 is its bounded noise; 0.1-0.2 for Gaussian noise and outliers (which are then rejected).
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="FitToSamples"
                         command="SetFitToSamples"
                         label="Fit To Samples"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation short_help="Move the surface's vertices onto a local fit of the samples.">
          Beyond the thesis: a weighted quadratic fit of the nearby samples, combined with the midrange of the samples in the centre's tube. Before Cocone the selected centres move onto it and take its normal; after it every vertex moves along the mesh normal. Off keeps the centres and their estimated normals (the thesis).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="SubdivisionLevels"
                         command="SetSubdivisionLevels"
                         label="Subdivision Levels"
                         number_of_elements="1"
                         default_values="1">
        <IntRangeDomain name="range" min="0" max="3"/>
        <Documentation short_help="Rounds of splitting the edges that sag, new vertices fitted to the samples.">
          Beyond the thesis: each round fits every edge's midpoint to the samples and splits the edges whose fit is significantly off the chord (triangles split 1-to-2, 3 or 4); the topology is unchanged. 0 is the thesis's output.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="RepairSurface"
                         command="SetRepairSurface"
                         label="Repair Surface"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation short_help="Remove triangles no samples lie under; make a sparse extraction a manifold and close its supported holes.">
          Beyond the thesis: triangles with no samples under them are removed (the walk caps the rim of an open sample). Where the extraction is then not a closed manifold (a sample too sparse for the walk), each non-manifold edge keeps its flattest pair of triangles, pinched vertices are split, and holes of at most 64 edges and 6 feature sizes across are closed when samples lie under their patch and it crosses neither itself nor the mesh; the rim of an open sample and a loop around a handle stay open. Off for the thesis's output.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Watertight"
                         command="SetWatertight"
                         label="Watertight"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation short_help="Output the interface of an inside/outside labelling of the Delaunay tetrahedra: closed on every input.">
          Beyond the thesis: the output is the interface of an inside/outside labelling of the Delaunay tetrahedra of the selected centres (a minimum cut with the oriented normals as votes and the thesis's Cocone triangles as the cheapest cut, after Labatut, Pons and Keriven 2009). It keeps the thesis's triangles where the extraction has them and completes the rest, so the output is a closed, oriented 2-manifold on every input; cell data Certified marks the thesis's triangles. Repair Surface and Remove Crossings apply only when it is off. Off for the thesis's output.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="RemoveCrossings"
                         command="SetRemoveCrossings"
                         label="Remove Crossings"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation short_help="Remove the triangles of crossing pairs from an output that is not closed.">
          Beyond the thesis: an output that is not closed (a sample too sparse at a thin part, whose sheets the extraction then crosses) has the triangles of its crossing pairs removed and is made a 2-manifold again, so that it is embedded; its holes grow by those triangles. A closed output is never cut open, nor one that would lose half its triangles. Only with Repair Surface (ignored when it is off). Off for the thesis's output.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="FeatureSizeIterations"
                         command="SetFeatureSizeIterations"
                         label="Feature Size Iterations"
                         number_of_elements="1"
                         default_values="2"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="10"/>
        <Documentation short_help="Rounds of the feature-size estimate.">
          Used when Feature Size is 0.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NumberOfThreads"
                         command="SetNumberOfThreads"
                         label="Number Of Threads"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1024"/>
        <Documentation short_help="Threads for the estimation (0 = all cores).">
          The result does not depend on it.
        </Documentation>
      </IntVectorProperty>

      <OutputPort index="0" name="Surface">
        <Documentation>
          The triangle mesh, oriented outwards, with point data Normals and
          SourceSampleId; field data FeatureSize, FeatureSizeEstimated, CoconeAngleUsed,
          NotConverged, Outliers, RemovedUnsupported, RemovedNonManifold, HolesFilled,
          RemovedCrossing, Closed, Components, EulerCharacteristic, SelfIntersections
          (crossing pairs of triangles, a warning when any).
        </Documentation>
      </OutputPort>
      <OutputPort index="1" name="Center Points">
        <Documentation>
          Every estimated centre point with EstimatedNormal, InitialRadius, CoarseRadius,
          CoarseWidth, TubeRadius, CylinderHeight, RefinedCount, CoarseConverged,
          Selected (1 selected, 0 pruned, 2 outlier) and SourceSampleId.
        </Documentation>
      </OutputPort>
      <Hints>
        <ShowInMenu category="Faithful"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="DelPSCMesher"
                 class="vtkDelPSCMesher"
                 label="DelPSC Mesher">
      <Documentation
          short_help="DelPSC: Delaunay meshing of a piecewise smooth complex (sharp edges, corners, boundaries, non-manifold edges) given as a polygonal model."
          long_help="Reads the model as a piecewise smooth complex (curves: sharp, boundary and non-manifold edges; corners; patches), protects the curves with balls and refines a weighted Delaunay triangulation until the disk condition holds at every vertex and no triangle is larger than Lambda.">
        1-faces are chains of sharp edges (normals differing by more than Feature Angle),
        boundary and non-manifold edges, and the edges between different values of the
        optional patch-id cell array; 0-faces are where they end, meet, branch or turn
        sharply; 2-faces are the patches between them. Protect covers the curves with
        protecting balls (weighted points); Mesh2Complex refines the weighted Delaunay
        triangulation by the disk condition D1-D4 and the size bound Lambda. Output 0:
        the mesh with cell PatchId, point Normals, FaceDimension and FaceId; output 1:
        the protected curves (CurveId); output 2: the protecting balls (Radius).
        Field data: Lambda, DiskConditionViolations, ClosedManifold, EulerCharacteristic,
        the numbers of corners, curves and patches.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation short_help="A polygonal model (polygons are triangulated).">
          Closed or open, manifold or not; polygons and strips are triangulated,
          vertices and lines ignored. Self-intersecting models are meshed with a warning.
        </Documentation>
      </InputProperty>
      <DoubleVectorProperty name="FeatureAngle" command="SetFeatureAngle"
                            number_of_elements="1" default_values="30">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation short_help="Angle (degrees) between facet normals above which an edge is a feature curve.">
          The convention of vtkFeatureEdges: an edge whose two triangles' normals differ
          by more than this angle is sharp; sharp chains become protected curves.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Lambda" command="SetLambda"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation short_help="Largest protecting ball and triangle size, in input units; 0 = 5% of the model's smallest dimension.">
          The input scale of DelPSC. 0 (default) takes 5% of the smallest dimension of the
          model (its minimum width, so the result does not depend on its orientation), as
          in the paper's experiments.
        </Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="PatchIdArrayName" command="SetPatchIdArrayName"
                            number_of_elements="1" default_values="" panel_visibility="advanced">
        <Documentation short_help="Name of an optional cell array whose different values separate patches; empty = none.">
          Edges between triangles of different values become feature curves too.
        </Documentation>
      </StringVectorProperty>
      <IdTypeVectorProperty name="MaxNumberOfPoints" command="SetMaxNumberOfPoints"
                            number_of_elements="1" default_values="500000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="16"/>
        <Documentation short_help="Refinement stops at this many points and says so.">
          A bound on the refinement: when reached, the mesh built so far is the output and
          a warning says so (field data PointCapReached = 1).
        </Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="GlobalDiskRefinement" command="SetGlobalDiskRefinement"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation short_help="Step 2(a) compares the largest triangle and ball over the whole mesh, as the paper states it.">
          Off (default): the comparison is made around the vertex that fails the disk
          condition, which refines where the failure is.
        </Documentation>
      </IntVectorProperty>
      <OutputPort name="Mesh" index="0"/>
      <OutputPort name="Curves" index="1"/>
      <OutputPort name="Protecting Balls" index="2"/>
      <Hints>
        <ShowInMenu category="Faithful"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="LipschitzChewMesher"
                 class="vtkLipschitzChewMesher"
                 label="Lipschitz Chew Mesher">
      <Documentation
          short_help="Chew's furthest-point surface mesher on a closed triangle mesh (Boissonnat-Oudot)."
          long_help="Remeshes a closed triangle mesh with Chew's algorithm: restricted Delaunay facets, refined until every surface Delaunay ball has radius at most Epsilon and every angle is at least 30 degrees.">
        The restricted Delaunay triangulation of a sample of the surface (the facets
        whose dual Voronoi edge meets it) is refined by inserting the center of the
        surface Delaunay ball of a facet whose radius exceeds Epsilon or whose
        radius-edge ratio exceeds Max Radius Edge Ratio, largest ball first. Epsilon 0
        chooses it from the Lipschitz estimate (Theorem 3.3 (ii) from the normal deviation
        between facets sharing a vertex, Theorem 7.1 for Epsilon). Output: a closed,
        outward-oriented triangle mesh with point Normals and cell SurfaceBallRadius;
        field data holds the certificate (LipschitzConstant, LipschitzAngle,
        LipschitzRadius, NormalDeviation, Epsilon, PreconditionsHold, HausdorffBound,
        MaxRadiusEdgeRatio, MinAngle, ClosedManifold, EulerCharacteristic, EpsilonChoice).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation short_help="Closed triangle mesh (polygons are triangulated).">
          A closed surface mesh; polygons and strips are triangulated, vertices and lines
          ignored. Open, non-manifold or self-intersecting meshes are meshed with a warning.
        </Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Epsilon" command="SetEpsilon"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation
            short_help="Largest surface-Delaunay-ball radius, in input units; 0 = from the Lipschitz estimate.">
          Chew's size bound. 0 (default) estimates the Lipschitz constant k = tan(theta)
          and the Lipschitz radius lr_k of the surface and takes Epsilon just below
          Theorem 7.1's bound cos^2(theta) / (7 sqrt(1 + cos^4(theta))) lr_k; when no theta
          below 19.1 degrees works (creases of 90 degrees), a practical Epsilon is used
          and the certificate (field data) says the theorem does not apply.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaxRadiusEdgeRatio" command="SetMaxRadiusEdgeRatio"
                            number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="100"/>
        <Documentation short_help="Largest radius-edge ratio of a triangle; 1 = every angle at least 30 degrees.">
          Chew's shape bound: a restricted triangle whose circumradius over shortest
          edge exceeds it is refined. 1 (default) gives angles of at least 30 degrees.
        </Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="MaxNumberOfPoints" command="SetMaxNumberOfPoints"
                            number_of_elements="1" default_values="1000000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="4"/>
        <Documentation short_help="Refinement stops at this many points and says so.">
          A bound on the refinement: when reached, the mesh built so far is the output
          and a warning says so (field data PointCapReached = 1).
        </Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty name="RelativeSampleSpacing" command="SetRelativeSampleSpacing"
                            number_of_elements="1" default_values="0.0078125" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0001" max="0.25"/>
        <Documentation short_help="Spacing of the surface sample behind the Lipschitz estimate, relative to the bounding-box diagonal.">
          The surface is sampled at this spacing (relative to the bounding-box diagonal;
          default 1/128) to estimate its Lipschitz radius and to seed the refinement.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Faithful"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="sources">
    <SourceProxy name="LipschitzChewImplicitMesher"
                 class="vtkLipschitzChewMesher"
                 label="Lipschitz Chew Implicit Mesher">
      <Documentation
          short_help="Chew's furthest-point mesher on the zero set of an implicit function (Boissonnat-Oudot)."
          long_help="Meshes the zero set of an implicit function inside Bounds with Chew's algorithm, Epsilon from the Lipschitz estimate.">
        Meshes the surface where the implicit function is zero (negative inside) within
        Bounds: restricted Delaunay facets refined until every surface Delaunay ball has
        radius at most Epsilon and every angle is at least 30 degrees. A sphere or a box
        gives a closed surface; a plane or a cylinder is cut by the bounds and the
        result is open (a warning says so). Epsilon 0 chooses it from a sampled estimate
        of the Lipschitz radius (Theorem 7.1). Output and certificate as for Lipschitz
        Chew Mesher.
      </Documentation>
      <ProxyProperty name="ImplicitFunction" command="SetImplicitFunction" label="Surface">
        <ProxyGroupDomain name="groups">
          <Group name="implicit_functions"/>
        </ProxyGroupDomain>
        <ProxyListDomain name="proxy_list">
          <Proxy group="implicit_functions" name="Sphere"/>
          <Proxy group="implicit_functions" name="Box"/>
          <Proxy group="implicit_functions" name="Cylinder"/>
          <Proxy group="implicit_functions" name="Plane"/>
        </ProxyListDomain>
        <Documentation short_help="The implicit function whose zero set is meshed.">
          The surface is the zero set of this function, negative inside.
        </Documentation>
      </ProxyProperty>
      <DoubleVectorProperty name="Bounds" command="SetBounds"
                            number_of_elements="6" default_values="-1 1 -1 1 -1 1">
        <Documentation short_help="Region (xmin, xmax, ymin, ymax, zmin, zmax) that holds the surface.">
          The mesher samples and clips to this box; a surface that leaves it is cut.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Epsilon" command="SetEpsilon"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation
            short_help="Largest surface-Delaunay-ball radius, in input units; 0 = from the Lipschitz estimate.">
          Chew's size bound. 0 (default) estimates the Lipschitz constant k = tan(theta)
          and the Lipschitz radius lr_k of the surface and takes Epsilon just below
          Theorem 7.1's bound cos^2(theta) / (7 sqrt(1 + cos^4(theta))) lr_k; when no theta
          below 19.1 degrees works (creases of 90 degrees), a practical Epsilon is used
          and the certificate (field data) says the theorem does not apply.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaxRadiusEdgeRatio" command="SetMaxRadiusEdgeRatio"
                            number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="100"/>
        <Documentation short_help="Largest radius-edge ratio of a triangle; 1 = every angle at least 30 degrees.">
          Chew's shape bound: a restricted triangle whose circumradius over shortest
          edge exceeds it is refined. 1 (default) gives angles of at least 30 degrees.
        </Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="MaxNumberOfPoints" command="SetMaxNumberOfPoints"
                            number_of_elements="1" default_values="1000000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="4"/>
        <Documentation short_help="Refinement stops at this many points and says so.">
          A bound on the refinement: when reached, the mesh built so far is the output
          and a warning says so (field data PointCapReached = 1).
        </Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty name="RelativeSampleSpacing" command="SetRelativeSampleSpacing"
                            number_of_elements="1" default_values="0.0078125" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0001" max="0.25"/>
        <Documentation short_help="Spacing of the surface sample behind the Lipschitz estimate, relative to the bounding-box diagonal.">
          The surface is sampled at this spacing (relative to the bounding-box diagonal;
          default 1/128) to estimate its Lipschitz radius and to seed the refinement.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Faithful"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
