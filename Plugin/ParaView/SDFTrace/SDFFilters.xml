<!-- Filters of SDFTrace. Combine and Transform map SDFs to SDFs: their inputs and
     outputs are the boxes carrying node trees in their field data (vtkSDFFieldData).
     Sample, Mesh and Mesh Accuracy turn the SDF an input carries into an image, a mesh
     and mesh errors (vtkSDFSampler, vtkSDFMesher, vtkSDFMeshAccuracy). -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SDFCombine" class="vtkSDFCombine" label="SDF Combine">
      <Documentation short_help="CSG and smooth operators on SDFs.">
        Combines the SDFs of the selected inputs: union, intersection, difference (the
        first input minus the others), their smooth forms with a radius, or a blend of
        two inputs. The output carries the combined tree, so combinations nest.
      </Documentation>
      <InputProperty name="Input" command="AddInputConnection" clean_command="RemoveAllInputs"
        multiple_input="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataObject"/>
        </DataTypeDomain>
        <Documentation>Data carrying SDFs (SDF sources and filters).</Documentation>
      </InputProperty>
      <IntVectorProperty name="Operation" command="SetOperation" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Union"/>
          <Entry value="1" text="Intersection"/>
          <Entry value="2" text="Difference"/>
          <Entry value="3" text="Smooth Union"/>
          <Entry value="4" text="Smooth Intersection"/>
          <Entry value="5" text="Smooth Difference"/>
          <Entry value="6" text="Blend"/>
        </EnumerationDomain>
        <Documentation>The operator.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1"
        default_values="0.5">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="Operation" values="3 4 5"/></Hints>
        <Documentation>Smoothing radius of the smooth operators.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="RadiusExpression" command="SetRadiusExpression"
        number_of_elements="1" default_values="">
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="Operation" values="3 4 5"/></Hints>
        <Documentation>A time expression for the radius (e.g. 0.5+0.25*sin(t)); overrides Radius.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Factor" command="SetFactor" number_of_elements="1"
        default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="Operation" value="6"/></Hints>
        <Documentation>Blend factor (0: the first input, 1: the second).</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="FactorExpression" command="SetFactorExpression"
        number_of_elements="1" default_values="">
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="Operation" value="6"/></Hints>
        <Documentation>A time expression for the factor; overrides Factor.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="ProxyBounds" command="SetProxyBounds" number_of_elements="6"
        default_values="0 -1 0 -1 0 -1" panel_visibility="advanced">
        <Documentation>Box output for an unbounded result, and a limit of a bounded one.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="SDF"/>
        <!-- the output is the SDF's box: show the traced surface, not the box -->
        <RepresentationType view="RenderView" type="SDF Surface"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SDFTransform" class="vtkSDFTransformFilter" label="SDF Transform">
      <Documentation short_help="Transforms, deforms or rounds an SDF.">
        Puts a node above the input's SDF: translate, rotate (degrees), uniform or
        non-uniform scale, twist or bend (radians per unit length), round or onion.
        Expression, when set, replaces the operation's scalar by a time expression.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataObject"/>
        </DataTypeDomain>
        <Documentation>Data carrying an SDF.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Operation" command="SetOperation" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Translate"/>
          <Entry value="1" text="Rotate"/>
          <Entry value="2" text="Scale"/>
          <Entry value="3" text="Non-Uniform Scale"/>
          <Entry value="4" text="Twist"/>
          <Entry value="5" text="Bend"/>
          <Entry value="6" text="Round"/>
          <Entry value="7" text="Onion"/>
        </EnumerationDomain>
        <Documentation>The node put above the input's tree.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Translation" command="SetTranslation" number_of_elements="3"
        default_values="0 0 0">
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="Operation" value="0"/></Hints>
        <Documentation>Offset of the translation.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RotationAxis" command="SetRotationAxis" number_of_elements="3"
        default_values="0 1 0">
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="Operation" value="1"/></Hints>
        <Documentation>Axis of the rotation (through the origin).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RotationAngle" command="SetRotationAngle"
        number_of_elements="1" default_values="0">
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="Operation" value="1"/></Hints>
        <Documentation>Angle of the rotation in degrees.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ScaleFactor" command="SetScaleFactor" number_of_elements="1"
        default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="Operation" value="2"/></Hints>
        <Documentation>Uniform scale factor.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ScaleFactors" command="SetScaleFactors" number_of_elements="3"
        default_values="1 1 1">
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="Operation" value="3"/></Hints>
        <Documentation>Scale factors along X, Y and Z.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TwistAxis" command="SetTwistAxis" number_of_elements="3"
        default_values="0 1 0">
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="Operation" value="4"/></Hints>
        <Documentation>Axis of the twist (through the origin).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TwistRate" command="SetTwistRate" number_of_elements="1"
        default_values="0">
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="Operation" value="4"/></Hints>
        <Documentation>Twist in radians per unit length along the axis.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BendRate" command="SetBendRate" number_of_elements="1"
        default_values="0">
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="Operation" value="5"/></Hints>
        <Documentation>Bend in radians per unit length along X, in the XY plane.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RoundRadius" command="SetRoundRadius" number_of_elements="1"
        default_values="0.1">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="Operation" value="6"/></Hints>
        <Documentation>How far the surface grows (rounding its edges).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="OnionThickness" command="SetOnionThickness"
        number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="Operation" value="7"/></Hints>
        <Documentation>Half thickness of the shell.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="Expression" command="SetExpression" number_of_elements="1"
        default_values="">
        <Documentation>Time expression replacing the operation's scalar (angle, factor, rate,
        radius or thickness), e.g. 45*t.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="ProxyBounds" command="SetProxyBounds" number_of_elements="6"
        default_values="0 -1 0 -1 0 -1" panel_visibility="advanced">
        <Documentation>Box output for an unbounded result, and a limit of a bounded one.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="SDF"/>
        <!-- the output is the SDF's box: show the traced surface, not the box -->
        <RepresentationType view="RenderView" type="SDF Surface"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SDFSample" class="vtkSDFSampler" label="SDF Sample">
      <Documentation short_help="Samples an SDF on a regular grid.">
        Samples the input's SDF on a grid over its padded bounds (vtkSDFSampler): point
        data Distance (and Gradient). The image keeps the SDF arrays.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataObject"/>
        </DataTypeDomain>
        <Documentation>Data carrying an SDF.</Documentation>
      </InputProperty>
      <IntVectorProperty name="SampleDimensions" command="SetSampleDimensions"
        number_of_elements="3" default_values="64 64 64">
        <IntRangeDomain name="range" min="2 2 2"/>
        <Documentation>Points of the grid along X, Y and Z.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BoundsPadding" command="SetBoundsPadding"
        number_of_elements="1" default_values="0.05" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Growth of the SDF's bounds on each side, a fraction of the largest side.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ComputeGradients" command="SetComputeGradients"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Also output the gradient.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NarrowBand" command="SetNarrowBand" number_of_elements="1"
        default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Exact values only within BandWidth of the surface, clamped beyond.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BandWidth" command="SetBandWidth" number_of_elements="1"
        default_values="0">
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="NarrowBand" value="1"/></Hints>
        <Documentation>Half width of the band (0: three voxels).</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="SDF"/></Hints>
    </SourceProxy>

    <SourceProxy name="SDFLevelSet" class="vtkSDFLevelSetFilter" label="SDF Level Set">
      <Documentation short_help="Makes an image of distances an SDF (a grid node).">
        Turns an image of signed distances (a .vdb import, an SDF Sample) into SDF data
        (vtkSDFLevelSetFilter): the image's box carrying a grid node, sampled trilinearly,
        which the SDF Surface representation sphere-traces and the SDF filters take.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>An image whose point array holds signed distances (negative inside).</Documentation>
      </InputProperty>
      <StringVectorProperty name="ArrayName" command="SetArrayName" number_of_elements="1"
        default_values="">
        <Documentation>Point array of distances (empty: the active scalars).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="IsoValue" command="SetIsoValue" number_of_elements="1"
        default_values="0">
        <Documentation>The level traced as the surface.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Background" command="SetBackground" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Clamp of the distances (0: the level set's background, else none).</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="SDF"/></Hints>
    </SourceProxy>

    <SourceProxy name="SDFMesh" class="vtkSDFMesher" label="SDF Mesh">
      <Documentation short_help="Triangulates an SDF's iso-surface.">
        Meshes the input's SDF with flying edges on a grid over its padded bounds
        (vtkSDFMesher, sparse narrow-band blocks by default). The mesh keeps the SDF
        arrays, so SDF Mesh Accuracy can compare the two.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataObject"/>
        </DataTypeDomain>
        <Documentation>Data carrying an SDF.</Documentation>
      </InputProperty>
      <IntVectorProperty name="SampleDimensions" command="SetSampleDimensions"
        number_of_elements="3" default_values="64 64 64">
        <IntRangeDomain name="range" min="2 2 2"/>
        <Documentation>Points of the grid along X, Y and Z.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BoundsPadding" command="SetBoundsPadding"
        number_of_elements="1" default_values="0.05" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Growth of the SDF's bounds on each side, a fraction of the largest side.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="IsoValue" command="SetIsoValue" number_of_elements="1"
        default_values="0">
        <Documentation>The level of the surface (0: the SDF's own surface).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Sparse" command="SetSparse" number_of_elements="1"
        default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Sample only the blocks that may hold the surface.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeNormals" command="SetComputeNormals"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Point normals from the SDF's gradient.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="SDF"/></Hints>
    </SourceProxy>

    <SourceProxy name="SDFMeshAccuracy" class="vtkSDFMeshAccuracy"
      label="SDF Mesh Accuracy">
      <Documentation short_help="Distance and normal errors of a mesh against an SDF.">
        Adds DistanceError and NormalError point arrays (and summary field arrays) to a
        surface mesh, measured against an SDF: the SDF input when given, else the mesh's
        own SDF arrays (SDF Mesh keeps them).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The surface mesh.</Documentation>
      </InputProperty>
      <InputProperty name="SDF" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataObject"/>
        </DataTypeDomain>
        <Hints><Optional/></Hints>
        <Documentation>Data carrying the SDF (optional).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="IsoValue" command="SetIsoValue" number_of_elements="1"
        default_values="0">
        <Documentation>The level the mesh represents.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="SDF"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
