<ServerManagerConfiguration>
  <!-- SPDX-License-Identifier: GPL-3.0-or-later -->
  <ProxyGroup name="filters">
    <!-- ================================================================== -->
    <SourceProxy name="RicciFlowCircleDomain" class="vtkRicciFlowCircleDomain"
                 label="Ricci Flow Circle Domain">
      <Documentation
        short_help="Conformal map of a poly-annulus surface onto a circle domain."
        long_help="Maps a genus-0 triangle surface with one or more boundary loops conformally onto the unit disk with circular holes, by discrete surface Ricci flow (stage 1 of Su et al., CAGD 2016).">
        The exterior boundary becomes the unit circle centred at the origin and every other
        boundary loop a circle inside it. Outputs the point arrays TCoords (active texture
        coordinates), ConformalFactor and BoundaryLoop, the cell arrays AreaDistortion and
        AngleDistortion, and the field arrays HoleCenters, HoleRadii and solver statistics.
        Apply "OMT Area Preserving" next to remove the area distortion.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A genus-0 triangle surface with at least one boundary loop.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Scheme" command="SetScheme" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Circle packing (paper)"/>
          <Entry value="1" text="Vertex scaling"/>
        </EnumerationDomain>
        <Documentation>Discrete conformal scheme: vertex scaling (discrete conformal equivalence
          with intrinsic Delaunay flips; converges on every real mesh tested) or the paper's
          circle packing metric with fixed intersection angles (slightly lower angle error where
          it converges).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ExteriorBoundary" command="SetExteriorBoundary"
                         number_of_elements="1" default_values="-1">
        <IntRangeDomain name="range" min="-1"/>
        <Documentation>Boundary loop that becomes the unit circle, in the order of the loops'
          smallest point id; -1 picks the loop that is longest in 3-D.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CurvatureTolerance" command="SetCurvatureTolerance"
                            number_of_elements="1" default_values="1e-9" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-14" max="1"/>
        <Documentation>Newton stops when the largest curvature error (radians) is below this.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RoundnessTolerance" command="SetRoundnessTolerance"
                            number_of_elements="1" default_values="1e-6" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-12" max="1"/>
        <Documentation>Stop when every boundary loop is round to this (max relative deviation
          from its fitted circle).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumIterations" command="SetMaximumIterations"
                         number_of_elements="1" default_values="500" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1000000"/>
        <Documentation>Largest number of Newton steps in all.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="HarmonicInterior" command="SetHarmonicInterior"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Replace the interior points by the harmonic (least-squares conformal)
          map with the boundary held on its circles, where that lowers the angle error.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputFlattened" command="SetOutputFlattened"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Output the flat map (u, v, 0) instead of the 3-D surface.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="TCoordsArrayName" command="SetTCoordsArrayName"
                            number_of_elements="1" default_values="TCoords" panel_visibility="advanced">
        <Documentation>Name of the texture-coordinate point array.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ConformalFactorArrayName" command="SetConformalFactorArrayName"
                            number_of_elements="1" default_values="ConformalFactor"
                            panel_visibility="advanced">
        <Documentation>Name of the conformal-factor point array.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="BoundaryLoopArrayName" command="SetBoundaryLoopArrayName"
                            number_of_elements="1" default_values="BoundaryLoop"
                            panel_visibility="advanced">
        <Documentation>Name of the boundary-label point array.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="AreaDistortionArrayName" command="SetAreaDistortionArrayName"
                            number_of_elements="1" default_values="AreaDistortion"
                            panel_visibility="advanced">
        <Documentation>Name of the area-distortion cell array.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="AngleDistortionArrayName" command="SetAngleDistortionArrayName"
                            number_of_elements="1" default_values="AngleDistortion"
                            panel_visibility="advanced">
        <Documentation>Name of the angle-distortion cell array.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="StatusInfo" command="GetStatus" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>Status code of the last execution (0 = success).</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="StatusMessageInfo" command="GetStatusMessage"
                            information_only="1">
        <SimpleStringInformationHelper/>
        <Documentation>One-line message of the last execution.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="Parameterization"/>
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
    <SourceProxy name="OMTAreaPreserving" class="vtkOMTAreaPreserving"
                 label="OMT Area Preserving">
      <Documentation
        short_help="Area-preserving map of a poly-annulus onto the unit disk by optimal mass transport."
        long_help="Composes the conformal circle-domain map with the semi-discrete optimal mass transport map of the unit disk, so that every face takes the share of the disk it has of the surface (stage 2 of Su et al., CAGD 2016).">
        Apply after "Ricci Flow Circle Domain" (on a raw surface it runs that stage first).
        Hole Area Scale and Hole Scales set how much of the disk the holes take; an importance
        array enlarges (values above 1) or shrinks (below 1) the regions it covers. Outputs the
        area-preserving map as active TCoords, the conformal map as ConformalTCoords and the
        cell arrays AreaDistortion and AngleDistortion.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="any" optional="1"/>
        <Documentation>The output of Ricci Flow Circle Domain, or a raw poly-annulus surface.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Tolerance" command="SetTolerance" number_of_elements="1"
                            default_values="1e-8" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-14" max="1"/>
        <Documentation>Newton stops when the largest relative cell-area error is below this.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumIterations" command="SetMaximumIterations"
                         number_of_elements="1" default_values="100" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100000"/>
        <Documentation>Largest number of Newton steps.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FaceAreaRefinementSteps" command="SetFaceAreaRefinementSteps"
                         number_of_elements="1" default_values="10" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Levenberg-Marquardt steps, at most per pass, that fit every face's 2-D area to its 3-D share after the transport map (0 = the paper's centroid map; inverted faces are untangled either way).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="HoleAreaScale" command="SetHoleAreaScale" number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="1e-6" max="1e6"/>
        <Documentation>Factor on the share of the disk every hole takes, relative to the
          circle domain.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HoleScales" command="SetHoleScale" clean_command="RemoveAllHoleScales"
                            repeat_command="1" use_index="1" number_of_elements_per_command="1"
                            number_of_elements="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-6" max="1e6"/>
        <Documentation>Per-hole factors on top of Hole Area Scale, for inner loops 1, 2, ...</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseImportanceArray" command="SetUseImportanceArray"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Scale target areas by the importance array.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="ImportanceArray" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2" animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="UseImportanceArray" value="1"/>
        </Hints>
        <Documentation>Point or cell array of positive factors on the target area.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="OutputFlattened" command="SetOutputFlattened"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Output the flat map (u, v, 0) instead of the 3-D surface.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ExteriorBoundary" command="SetExteriorBoundary"
                         number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <IntRangeDomain name="range" min="-1"/>
        <Documentation>Exterior loop used when stage 1 has to run first (-1 = longest).</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="TCoordsArrayName" command="SetTCoordsArrayName"
                            number_of_elements="1" default_values="TCoords" panel_visibility="advanced">
        <Documentation>Name of the area-preserving texture-coordinate point array.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ConformalTCoordsArrayName" command="SetConformalTCoordsArrayName"
                            number_of_elements="1" default_values="ConformalTCoords"
                            panel_visibility="advanced">
        <Documentation>Name of the conformal-map point array (read and kept).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="BoundaryLoopArrayName" command="SetBoundaryLoopArrayName"
                            number_of_elements="1" default_values="BoundaryLoop"
                            panel_visibility="advanced">
        <Documentation>Name of the boundary-label point array.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="AreaDistortionArrayName" command="SetAreaDistortionArrayName"
                            number_of_elements="1" default_values="AreaDistortion"
                            panel_visibility="advanced">
        <Documentation>Name of the area-distortion cell array.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="AngleDistortionArrayName" command="SetAngleDistortionArrayName"
                            number_of_elements="1" default_values="AngleDistortion"
                            panel_visibility="advanced">
        <Documentation>Name of the angle-distortion cell array.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="StatusInfo" command="GetStatus" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>Status code of the last execution (0 = success).</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="StatusMessageInfo" command="GetStatusMessage"
                            information_only="1">
        <SimpleStringInformationHelper/>
        <Documentation>One-line message of the last execution.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="Parameterization"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
