<ServerManagerConfiguration>
  <!-- SLIM-VTK in ParaView: docs/paraview.md -->
  <ProxyGroup name="sources">
    <SourceProxy name="SLIMTreeReader" class="vtkSLIMDistributedReader" label="SLIM Tree Reader">
      <Documentation short_help="Reads a SLIM tree (.slim2t, .slim2, .vtp), one spatial piece per rank.">
        Reads a SLIM tree with vtkSLIMReader. On N ranks each rank gets a box of space balanced
        by leaf count and, as ghosts, the leaves of other boxes whose blend spheres reach into
        its own, so that the SLIM Surface representation draws each piece exactly inside its box.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The SLIM tree file.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Orientation" command="SetOrientation" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Default" />
          <Entry value="1" text="From File" />
          <Entry value="2" text="Oriented" />
          <Entry value="3" text="Unoriented" />
        </EnumerationDomain>
        <Documentation>vtkSLIMReader's orientation policy.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Distribute" command="SetDistribute" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Partition the tree among the ranks (else rank 0 holds it all).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="GhostRadiusFactor" command="SetGhostRadiusFactor"
        number_of_elements="1" default_values="1.5">
        <DoubleRangeDomain name="range" min="1" max="10" />
        <Documentation>Ghost reach in support radii; at least the representation's SLIMBlendRadiusFactor.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="BalanceMode" command="SetBalanceMode"
        number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Leaves" />
          <Entry value="1" text="Support Area" />
          <Entry value="2" text="View Footprint" />
        </EnumerationDomain>
        <Documentation>What the partition balances besides the leaf count: nothing, the leaves' support area, or their projected area seen from BalanceViewPoint (set it to the camera position: the fragments each rank shades).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BalanceViewPoint" command="SetBalanceViewPoint"
        number_of_elements="3" default_values="0 0 0">
        <Documentation>The camera position the View Footprint balance weighs the leaves from; setting it re-partitions.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ReaderFactory extensions="slim2t slim2 vtp" file_description="SLIM tree" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="SLIMPointCloudReader" class="vtkSLIMPointCloudReader"
      label="SLIM Point Cloud Reader">
      <Documentation short_help="Points with outward normals (PLY, OBJ, OFF, STL, XYZ) to fit.">
        vtkSLIMPointCloudReader: oriented points for the SLIM Fit filter.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The point cloud or mesh file.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="ply obj off stl xyz" file_description="SLIM oriented points" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="SLIMFit" class="vtkSLIMFitter" label="SLIM Fit">
      <Documentation short_help="Fits a SLIM tree to oriented points (vtkSLIMFitter).">
        Adaptive octree of quadric or plane fits to points with outward Normals. The fit runs on
        the points each rank holds: fit on one rank (pvbatch, or a point reader, which puts every
        point on rank 0) and write the tree, then read it with the SLIM Tree Reader to distribute.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
      </InputProperty>
      <DoubleVectorProperty name="Tolerance" command="SetTolerance" number_of_elements="1"
        default_values="0.001">
        <DoubleRangeDomain name="range" min="1e-9" max="1" />
        <Documentation>Error tolerance, a fraction of the bounding-box diagonal.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumDepth" command="SetMaximumDepth" number_of_elements="1"
        default_values="12">
        <IntRangeDomain name="range" min="0" max="20" />
      </IntVectorProperty>
      <IntVectorProperty name="MinimumPoints" command="SetMinimumPoints" number_of_elements="1"
        default_values="15">
        <IntRangeDomain name="range" min="1" max="100000" />
      </IntVectorProperty>
      <IntVectorProperty name="FaceSampledMinimumPoints" command="SetFaceSampledMinimumPoints"
        number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="1" max="100000" />
        <Documentation>MinimumPoints of a coarse mesh's fit: where the face samples beyond
          one per crease face are at least a quarter of the fitted points.</Documentation>
      </IntVectorProperty>
      <!-- An IntVectorProperty for the vtkIdType setter, as ParaView's own vtkPointSource
           NumberOfPoints: ParaView has no IdTypeRangeDomain ("Could not create object of
           type: vtkSMIdTypeRangeDomain" on loading the plugin). -->
      <IntVectorProperty name="MaximumFitPoints" command="SetMaximumFitPoints"
        number_of_elements="1" default_values="4096">
        <IntRangeDomain name="range" min="64" max="2147483647" />
      </IntVectorProperty>
      <DoubleVectorProperty name="SupportFactor" command="SetSupportFactor" number_of_elements="1"
        default_values="0.75">
        <DoubleRangeDomain name="range" min="0.5" max="4" />
      </DoubleVectorProperty>
      <IntVectorProperty name="DegreePolicy" command="SetDegreePolicy" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Adaptive" />
          <Entry value="1" text="Linear" />
          <Entry value="2" text="Quadratic" />
        </EnumerationDomain>
      </IntVectorProperty>
      <DoubleVectorProperty name="NormalWeight" command="SetNormalWeight" number_of_elements="1"
        default_values="0.1">
        <DoubleRangeDomain name="range" min="1e-6" max="1000" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Regularization" command="SetRegularization"
        number_of_elements="1" default_values="1e-6">
        <DoubleRangeDomain name="range" min="0" max="1" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BoundingBoxPadding" command="SetBoundingBoxPadding"
        number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="0" max="1" />
      </DoubleVectorProperty>
      <IntVectorProperty name="StopAtDataResolution" command="SetStopAtDataResolution"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <IntVectorProperty name="ComputeBlendedError" command="SetComputeBlendedError"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <IntVectorProperty name="SampleFaces" command="SetSampleFaces"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Fit points sampled on a mesh's faces too, not only its vertices.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FaceSampleSpacing" command="SetFaceSampleSpacing"
        number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Spacing of the face samples over the diagonal (0: 0.5 sqrt(Tolerance)).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SharpFeatures" command="SetSharpFeatures"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Edge and corner nodes at creases and thin walls (adaptive degree only);
          the authors' formats (.slim2t, .slim2) cannot hold them: write .vtp, or turn this off.</Documentation>
      </IntVectorProperty>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="representations">
    <RepresentationProxy name="SLIMSurfaceRepresentation" class="vtkSLIMSurfaceRepresentation"
      processes="client|renderserver|dataserver" base_proxygroup="representations"
      base_proxyname="SurfaceRepresentation">
      <Documentation>
        A SLIM tree ray cast on the GPU by vtkSLIMMapper (each leaf of the delivered data).
      </Documentation>
      <IntVectorProperty name="SLIMDisplayMode" command="SetSLIMDisplayMode"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Shaded" />
          <Entry value="1" text="Normal" />
          <Entry value="2" text="Depth" />
          <Entry value="3" text="Node Id" />
          <Entry value="4" text="Weight Sum" />
          <Entry value="5" text="Level" />
          <Entry value="6" text="Support Spheres" />
          <Entry value="7" text="Billboards" />
        </EnumerationDomain>
      </IntVectorProperty>
      <IntVectorProperty name="SLIMBlendMode" command="SetSLIMBlendMode" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Hits" />
          <Entry value="1" text="Functions" />
        </EnumerationDomain>
      </IntVectorProperty>
      <DoubleVectorProperty name="SLIMBlendRadiusFactor" command="SetSLIMBlendRadiusFactor"
        number_of_elements="1" default_values="1.5">
        <DoubleRangeDomain name="range" min="1" max="4" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SLIMHitsBlendGate" command="SetSLIMHitsBlendGate"
        number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>The blend of hits' gate (vtkSLIMMapper::HitsBlendGate): pixels whose sum
        of weights is below it are drawn again behind, and dropped when still below (0: off;
        0.5 removes the fringes of fitted CAD parts).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SLIMCutMode" command="SetSLIMCutMode" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Leaves" />
          <Entry value="1" text="Level" />
          <Entry value="2" text="Error Threshold" />
          <Entry value="3" text="Screen Radius" />
          <Entry value="4" text="Screen Error" />
        </EnumerationDomain>
      </IntVectorProperty>
      <DoubleVectorProperty name="SLIMCutThreshold" command="SetSLIMCutThreshold"
        number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>The level, the error, or the pixel radius of the cut mode.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SLIMClipToRegion" command="SetSLIMClipToRegion"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <IntVectorProperty name="SLIMMeasurePasses" command="SetSLIMMeasurePasses"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
    </RepresentationProxy>

    <Extension name="GeometryRepresentation">
      <RepresentationType subproxy="SLIMSurfaceRepresentation" text="SLIM Surface"
        subtype="Surface" />
      <SubProxy>
        <Proxy name="SLIMSurfaceRepresentation" proxygroup="representations"
          proxyname="SLIMSurfaceRepresentation" />
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
          <Exception name="Representation" />
        </ShareProperties>
        <ExposedProperties>
          <Property name="SLIMDisplayMode" />
          <Property name="SLIMBlendMode" />
          <Property name="SLIMBlendRadiusFactor" />
          <Property name="SLIMHitsBlendGate" />
          <Property name="SLIMCutMode" />
          <Property name="SLIMCutThreshold" />
          <Property name="SLIMClipToRegion" />
          <Property name="SLIMMeasurePasses" />
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
