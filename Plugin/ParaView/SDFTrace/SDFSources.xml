<!-- Sources of SDFTrace: a scene from JSON and one source per primitive. Each outputs
     a small polydata, the SDF's box, carrying the node tree as JSON in its field data
     (vtkSDFFieldData); the "SDF Surface" representation sphere-traces it. -->
<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="SDFScene" class="vtkSDFSceneSource" label="SDF Scene">
      <Documentation short_help="An SDF scene from a JSON file or text.">
        Reads an SDF scene: SceneText (inline JSON) when it is not empty, else the JSON
        file FileName, else the embedded default scene. The text is a scene file
        (docs/scene-format.md) or a single node. The output is the SDF's box carrying its
        node tree as field data ("SDF", "SDFTime"); show it with the "SDF Surface"
        representation. When the SDF depends on time the source advertises a time range
        (and, with Number Of Time Steps above 1, time steps), so ParaView's animation
        drives its expressions.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0">
        <FileListDomain name="files"/>
        <Hints><FileChooser extensions="json" file_description="SDFTrace scene files"/></Hints>
        <Documentation>The scene file (JSON), used when Scene Text is empty.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="SceneText" command="SetSceneText" number_of_elements="1"
        default_values="">
        <Hints><Widget type="multi_line"/></Hints>
        <Documentation>Inline scene or node JSON; takes precedence over the file.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="AnimationTimeRange" label="Animation Time Range"
        command="SetTimeRange" number_of_elements="2" default_values="0 6.283185307179586">
        <Documentation>Time range advertised to the animation for a time-dependent SDF.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfTimeSteps" command="SetNumberOfTimeSteps"
        number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Time steps advertised across the range (0 or 1: the range only).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UseSceneTime" command="SetUseSceneTime" number_of_elements="1"
        default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Without an animation time, use the scene file's "time".</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Time" command="SetTime" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <Documentation>Time used without an animation time when Use Scene Time is off.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ProxyBounds" command="SetProxyBounds" number_of_elements="6"
        default_values="0 -1 0 -1 0 -1" panel_visibility="advanced">
        <Documentation>Box output for an unbounded SDF (e.g. a plane), and a limit of a
        bounded one; empty by default.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
        <Documentation>The advertised time steps.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimeRange" information_only="1">
        <TimeRangeInformationHelper/>
        <Documentation>The advertised time range.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="SDF"/>
        <!-- the output is the SDF's box: show the traced surface, not the box -->
        <RepresentationType view="RenderView" type="SDF Surface"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SDFSphere" class="vtkSDFPrimitiveSource" label="SDF Sphere">
      <Documentation short_help="A sphere (exact distance).">
        A sphere (exact distance). The output is the primitive's box carrying its SDF as field data; show it
        with the "SDF Surface" representation, or combine and transform it with the SDF
        filters.
      </Documentation>
      <StringVectorProperty name="NodeType" command="SetNodeType" number_of_elements="1"
        default_values="sphere" panel_visibility="never">
        <Documentation>The JSON type of the primitive.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Center" command="SetCenter" number_of_elements="3"
        default_values="0 0 0">
        <Documentation>The "center" parameter of the sphere node.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1"
        default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The "radius" parameter of the sphere node.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ProxyBounds" command="SetProxyBounds" number_of_elements="6"
        default_values="0 -1 0 -1 0 -1" panel_visibility="advanced">
        <Documentation>Box output for an unbounded primitive, and a limit of a bounded one
        (empty, the default for bounded primitives: no limit).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseColor" command="SetUseColor" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Give the node its own colour (shown with SDF Coloring "Nodes").</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NodeColor" command="SetColor" number_of_elements="3"
        default_values="0.8 0.8 0.8" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="UseColor" value="1"/></Hints>
        <Documentation>The node's colour.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="SDF"/>
        <!-- the output is the SDF's box: show the traced surface, not the box -->
        <RepresentationType view="RenderView" type="SDF Surface"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SDFBox" class="vtkSDFPrimitiveSource" label="SDF Box">
      <Documentation short_help="An axis-aligned box; Size holds its half sizes.">
        An axis-aligned box; Size holds its half sizes. The output is the primitive's box carrying its SDF as field data; show it
        with the "SDF Surface" representation, or combine and transform it with the SDF
        filters.
      </Documentation>
      <StringVectorProperty name="NodeType" command="SetNodeType" number_of_elements="1"
        default_values="box" panel_visibility="never">
        <Documentation>The JSON type of the primitive.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Center" command="SetCenter" number_of_elements="3"
        default_values="0 0 0">
        <Documentation>The "center" parameter of the box node.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Size" command="SetSize" number_of_elements="3"
        default_values="1 1 1">
        <Documentation>The "size" parameter of the box node.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ProxyBounds" command="SetProxyBounds" number_of_elements="6"
        default_values="0 -1 0 -1 0 -1" panel_visibility="advanced">
        <Documentation>Box output for an unbounded primitive, and a limit of a bounded one
        (empty, the default for bounded primitives: no limit).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseColor" command="SetUseColor" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Give the node its own colour (shown with SDF Coloring "Nodes").</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NodeColor" command="SetColor" number_of_elements="3"
        default_values="0.8 0.8 0.8" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="UseColor" value="1"/></Hints>
        <Documentation>The node's colour.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="SDF"/>
        <!-- the output is the SDF's box: show the traced surface, not the box -->
        <RepresentationType view="RenderView" type="SDF Surface"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SDFRoundedBox" class="vtkSDFPrimitiveSource" label="SDF Rounded Box">
      <Documentation short_help="A box with rounded edges; Size holds its half sizes, Radius the rounding.">
        A box with rounded edges; Size holds its half sizes, Radius the rounding. The output is the primitive's box carrying its SDF as field data; show it
        with the "SDF Surface" representation, or combine and transform it with the SDF
        filters.
      </Documentation>
      <StringVectorProperty name="NodeType" command="SetNodeType" number_of_elements="1"
        default_values="roundedBox" panel_visibility="never">
        <Documentation>The JSON type of the primitive.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Center" command="SetCenter" number_of_elements="3"
        default_values="0 0 0">
        <Documentation>The "center" parameter of the roundedBox node.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Size" command="SetSize" number_of_elements="3"
        default_values="1 1 1">
        <Documentation>The "size" parameter of the roundedBox node.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Radius" label="Rounding" command="SetRadius" number_of_elements="1"
        default_values="0.1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The "radius" parameter of the roundedBox node.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ProxyBounds" command="SetProxyBounds" number_of_elements="6"
        default_values="0 -1 0 -1 0 -1" panel_visibility="advanced">
        <Documentation>Box output for an unbounded primitive, and a limit of a bounded one
        (empty, the default for bounded primitives: no limit).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseColor" command="SetUseColor" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Give the node its own colour (shown with SDF Coloring "Nodes").</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NodeColor" command="SetColor" number_of_elements="3"
        default_values="0.8 0.8 0.8" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="UseColor" value="1"/></Hints>
        <Documentation>The node's colour.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="SDF"/>
        <!-- the output is the SDF's box: show the traced surface, not the box -->
        <RepresentationType view="RenderView" type="SDF Surface"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SDFTorus" class="vtkSDFPrimitiveSource" label="SDF Torus">
      <Documentation short_help="A torus about the Y axis.">
        A torus about the Y axis. The output is the primitive's box carrying its SDF as field data; show it
        with the "SDF Surface" representation, or combine and transform it with the SDF
        filters.
      </Documentation>
      <StringVectorProperty name="NodeType" command="SetNodeType" number_of_elements="1"
        default_values="torus" panel_visibility="never">
        <Documentation>The JSON type of the primitive.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Center" command="SetCenter" number_of_elements="3"
        default_values="0 0 0">
        <Documentation>The "center" parameter of the torus node.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MajorRadius" command="SetMajorRadius" number_of_elements="1"
        default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The "majorRadius" parameter of the torus node.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinorRadius" command="SetMinorRadius" number_of_elements="1"
        default_values="0.25">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The "minorRadius" parameter of the torus node.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ProxyBounds" command="SetProxyBounds" number_of_elements="6"
        default_values="0 -1 0 -1 0 -1" panel_visibility="advanced">
        <Documentation>Box output for an unbounded primitive, and a limit of a bounded one
        (empty, the default for bounded primitives: no limit).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseColor" command="SetUseColor" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Give the node its own colour (shown with SDF Coloring "Nodes").</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NodeColor" command="SetColor" number_of_elements="3"
        default_values="0.8 0.8 0.8" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="UseColor" value="1"/></Hints>
        <Documentation>The node's colour.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="SDF"/>
        <!-- the output is the SDF's box: show the traced surface, not the box -->
        <RepresentationType view="RenderView" type="SDF Surface"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SDFCapsule" class="vtkSDFPrimitiveSource" label="SDF Capsule">
      <Documentation short_help="A capsule: the points within Radius of the segment PointA-PointB.">
        A capsule: the points within Radius of the segment PointA-PointB. The output is the primitive's box carrying its SDF as field data; show it
        with the "SDF Surface" representation, or combine and transform it with the SDF
        filters.
      </Documentation>
      <StringVectorProperty name="NodeType" command="SetNodeType" number_of_elements="1"
        default_values="capsule" panel_visibility="never">
        <Documentation>The JSON type of the primitive.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="PointA" command="SetPointA" number_of_elements="3"
        default_values="0 -1 0">
        <Documentation>The "pointA" parameter of the capsule node.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PointB" command="SetPointB" number_of_elements="3"
        default_values="0 1 0">
        <Documentation>The "pointB" parameter of the capsule node.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1"
        default_values="0.5">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The "radius" parameter of the capsule node.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ProxyBounds" command="SetProxyBounds" number_of_elements="6"
        default_values="0 -1 0 -1 0 -1" panel_visibility="advanced">
        <Documentation>Box output for an unbounded primitive, and a limit of a bounded one
        (empty, the default for bounded primitives: no limit).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseColor" command="SetUseColor" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Give the node its own colour (shown with SDF Coloring "Nodes").</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NodeColor" command="SetColor" number_of_elements="3"
        default_values="0.8 0.8 0.8" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="UseColor" value="1"/></Hints>
        <Documentation>The node's colour.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="SDF"/>
        <!-- the output is the SDF's box: show the traced surface, not the box -->
        <RepresentationType view="RenderView" type="SDF Surface"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SDFCappedCylinder" class="vtkSDFPrimitiveSource" label="SDF Capped Cylinder">
      <Documentation short_help="A cylinder along Y of height 2 HalfHeight.">
        A cylinder along Y of height 2 HalfHeight. The output is the primitive's box carrying its SDF as field data; show it
        with the "SDF Surface" representation, or combine and transform it with the SDF
        filters.
      </Documentation>
      <StringVectorProperty name="NodeType" command="SetNodeType" number_of_elements="1"
        default_values="cappedCylinder" panel_visibility="never">
        <Documentation>The JSON type of the primitive.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Center" command="SetCenter" number_of_elements="3"
        default_values="0 0 0">
        <Documentation>The "center" parameter of the cappedCylinder node.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1"
        default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The "radius" parameter of the cappedCylinder node.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HalfHeight" command="SetHalfHeight" number_of_elements="1"
        default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The "halfHeight" parameter of the cappedCylinder node.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ProxyBounds" command="SetProxyBounds" number_of_elements="6"
        default_values="0 -1 0 -1 0 -1" panel_visibility="advanced">
        <Documentation>Box output for an unbounded primitive, and a limit of a bounded one
        (empty, the default for bounded primitives: no limit).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseColor" command="SetUseColor" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Give the node its own colour (shown with SDF Coloring "Nodes").</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NodeColor" command="SetColor" number_of_elements="3"
        default_values="0.8 0.8 0.8" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="UseColor" value="1"/></Hints>
        <Documentation>The node's colour.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="SDF"/>
        <!-- the output is the SDF's box: show the traced surface, not the box -->
        <RepresentationType view="RenderView" type="SDF Surface"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SDFInfiniteCylinder" class="vtkSDFPrimitiveSource" label="SDF Infinite Cylinder">
      <Documentation short_help="An infinite cylinder along Y (unbounded: ProxyBounds is the box shown).">
        An infinite cylinder along Y (unbounded: ProxyBounds is the box shown). The output is the primitive's box carrying its SDF as field data; show it
        with the "SDF Surface" representation, or combine and transform it with the SDF
        filters.
      </Documentation>
      <StringVectorProperty name="NodeType" command="SetNodeType" number_of_elements="1"
        default_values="cylinder" panel_visibility="never">
        <Documentation>The JSON type of the primitive.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Center" command="SetCenter" number_of_elements="3"
        default_values="0 0 0">
        <Documentation>The "center" parameter of the cylinder node.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1"
        default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The "radius" parameter of the cylinder node.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ProxyBounds" command="SetProxyBounds" number_of_elements="6"
        default_values="-3 3 -3 3 -3 3" panel_visibility="advanced">
        <Documentation>Box output for an unbounded primitive, and a limit of a bounded one
        (empty, the default for bounded primitives: no limit).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseColor" command="SetUseColor" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Give the node its own colour (shown with SDF Coloring "Nodes").</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NodeColor" command="SetColor" number_of_elements="3"
        default_values="0.8 0.8 0.8" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="UseColor" value="1"/></Hints>
        <Documentation>The node's colour.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="SDF"/>
        <!-- the output is the SDF's box: show the traced surface, not the box -->
        <RepresentationType view="RenderView" type="SDF Surface"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SDFCone" class="vtkSDFPrimitiveSource" label="SDF Cone">
      <Documentation short_help="A capped cone along Y: radius Radius1 at the bottom, Radius2 at the top.">
        A capped cone along Y: radius Radius1 at the bottom, Radius2 at the top. The output is the primitive's box carrying its SDF as field data; show it
        with the "SDF Surface" representation, or combine and transform it with the SDF
        filters.
      </Documentation>
      <StringVectorProperty name="NodeType" command="SetNodeType" number_of_elements="1"
        default_values="cone" panel_visibility="never">
        <Documentation>The JSON type of the primitive.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Center" command="SetCenter" number_of_elements="3"
        default_values="0 0 0">
        <Documentation>The "center" parameter of the cone node.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HalfHeight" command="SetHalfHeight" number_of_elements="1"
        default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The "halfHeight" parameter of the cone node.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Radius1" command="SetRadius1" number_of_elements="1"
        default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The "radius1" parameter of the cone node.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Radius2" command="SetRadius2" number_of_elements="1"
        default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The "radius2" parameter of the cone node.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ProxyBounds" command="SetProxyBounds" number_of_elements="6"
        default_values="0 -1 0 -1 0 -1" panel_visibility="advanced">
        <Documentation>Box output for an unbounded primitive, and a limit of a bounded one
        (empty, the default for bounded primitives: no limit).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseColor" command="SetUseColor" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Give the node its own colour (shown with SDF Coloring "Nodes").</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NodeColor" command="SetColor" number_of_elements="3"
        default_values="0.8 0.8 0.8" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="UseColor" value="1"/></Hints>
        <Documentation>The node's colour.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="SDF"/>
        <!-- the output is the SDF's box: show the traced surface, not the box -->
        <RepresentationType view="RenderView" type="SDF Surface"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SDFEllipsoid" class="vtkSDFPrimitiveSource" label="SDF Ellipsoid">
      <Documentation short_help="An ellipsoid with semi-axes Radii (a distance bound).">
        An ellipsoid with semi-axes Radii (a distance bound). The output is the primitive's box carrying its SDF as field data; show it
        with the "SDF Surface" representation, or combine and transform it with the SDF
        filters.
      </Documentation>
      <StringVectorProperty name="NodeType" command="SetNodeType" number_of_elements="1"
        default_values="ellipsoid" panel_visibility="never">
        <Documentation>The JSON type of the primitive.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Center" command="SetCenter" number_of_elements="3"
        default_values="0 0 0">
        <Documentation>The "center" parameter of the ellipsoid node.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Radii" command="SetRadii" number_of_elements="3"
        default_values="1 0.5 0.25">
        <Documentation>The "radii" parameter of the ellipsoid node.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ProxyBounds" command="SetProxyBounds" number_of_elements="6"
        default_values="0 -1 0 -1 0 -1" panel_visibility="advanced">
        <Documentation>Box output for an unbounded primitive, and a limit of a bounded one
        (empty, the default for bounded primitives: no limit).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseColor" command="SetUseColor" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Give the node its own colour (shown with SDF Coloring "Nodes").</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NodeColor" command="SetColor" number_of_elements="3"
        default_values="0.8 0.8 0.8" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="UseColor" value="1"/></Hints>
        <Documentation>The node's colour.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="SDF"/>
        <!-- the output is the SDF's box: show the traced surface, not the box -->
        <RepresentationType view="RenderView" type="SDF Surface"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SDFPlane" class="vtkSDFPrimitiveSource" label="SDF Plane">
      <Documentation short_help="The half-space below a plane (unbounded: ProxyBounds is the box shown).">
        The half-space below a plane (unbounded: ProxyBounds is the box shown). The output is the primitive's box carrying its SDF as field data; show it
        with the "SDF Surface" representation, or combine and transform it with the SDF
        filters.
      </Documentation>
      <StringVectorProperty name="NodeType" command="SetNodeType" number_of_elements="1"
        default_values="plane" panel_visibility="never">
        <Documentation>The JSON type of the primitive.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Normal" command="SetNormal" number_of_elements="3"
        default_values="0 1 0">
        <Documentation>The "normal" parameter of the plane node.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Offset" command="SetOffset" number_of_elements="1"
        default_values="0">
        <Documentation>The "offset" parameter of the plane node.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ProxyBounds" command="SetProxyBounds" number_of_elements="6"
        default_values="-5 5 -5 5 -5 5" panel_visibility="advanced">
        <Documentation>Box output for an unbounded primitive, and a limit of a bounded one
        (empty, the default for bounded primitives: no limit).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseColor" command="SetUseColor" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Give the node its own colour (shown with SDF Coloring "Nodes").</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NodeColor" command="SetColor" number_of_elements="3"
        default_values="0.8 0.8 0.8" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="UseColor" value="1"/></Hints>
        <Documentation>The node's colour.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="SDF"/>
        <!-- the output is the SDF's box: show the traced surface, not the box -->
        <RepresentationType view="RenderView" type="SDF Surface"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
