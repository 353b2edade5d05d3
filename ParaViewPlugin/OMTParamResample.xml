<ServerManagerConfiguration>
  <!-- SPDX-License-Identifier: GPL-3.0-or-later -->
  <ProxyGroup name="filters">
    <!-- ================================================================== -->
    <SourceProxy name="ParameterizationResample" class="vtkParameterizationResample"
                 label="Parameterization Resample">
      <Documentation
        short_help="Flat map: resample the point data of a parameterized surface onto an image of the unit disk."
        long_help="Turns a surface with texture coordinates in the unit disk (the output of OMT Area Preserving or Ricci Flow Circle Domain) into an image of the square [-1, 1]^2 in which every pixel shows the surface point its centre maps to.">
        Every point array of the input is interpolated barycentrically in the triangle that
        covers each pixel centre (float arrays stay float, other types become double) and is
        0 on pixels without surface. The image also holds SurfacePosition (the 3-D point each
        pixel shows, so that any point of the flat map can be found on the surface),
        vtkValidPointMask (1 surface, 0 elsewhere), PixelRegion (0 outside the unit disk,
        1 surface, 2 hole or gap inside the disk) and TriangleId (the covering input cell,
        -1 elsewhere). Pixel spacing is 2 / Resolution and pixel centres lie inside the
        square. With an area-preserving map equal areas of tissue get equal numbers of pixels
        (virtual colon flattening, cortical flat maps).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="2"/>
        <Documentation>A triangle surface with texture coordinates in the unit disk, e.g. the
          output of OMT Area Preserving.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="1"
                         default_values="512">
        <IntRangeDomain name="range" min="1" max="8192"/>
        <Documentation>Number of pixels along each side of the image (the image has
          Resolution x Resolution pixels).</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="TCoordsArrayName" command="SetTCoordsArrayName"
                            number_of_elements="1" default_values="" animateable="0">
        <ArrayListDomain name="array_list" attribute_type="TCoords"
                         input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>Point array of texture coordinates (the first two components are
          used); the list shows the 2-component point arrays. Default: the active texture
          coordinates of the input.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="MaskArrayName" command="SetMaskArrayName"
                            number_of_elements="1" default_values="vtkValidPointMask"
                            panel_visibility="advanced">
        <Documentation>Name of the output char array that is 1 on pixels showing the surface
          and 0 elsewhere.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="RegionArrayName" command="SetRegionArrayName"
                            number_of_elements="1" default_values="PixelRegion"
                            panel_visibility="advanced">
        <Documentation>Name of the output int array of pixel regions: 0 outside the unit disk,
          1 surface, 2 inside the disk but covered by no triangle (a hole or a gap).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="PositionArrayName" command="SetPositionArrayName"
                            number_of_elements="1" default_values="SurfacePosition"
                            panel_visibility="advanced">
        <Documentation>Name of the output array of the 3-D position of the surface point each
          pixel shows (3 components, 0 on pixels without surface).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="TriangleIdArrayName" command="SetTriangleIdArrayName"
                            number_of_elements="1" default_values="TriangleId"
                            panel_visibility="advanced">
        <Documentation>Name of the output array of the input cell covering each pixel (-1 on
          pixels without surface).</Documentation>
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
