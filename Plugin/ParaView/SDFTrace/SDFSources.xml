<!-- The scene source of SDFTrace: a scene from JSON. It outputs a small polydata, the
     SDF's box, carrying the node tree as JSON in its field data (vtkSDFFieldData); the
     "SDF Surface" representation sphere-traces it. The primitives' sources are generated
     from their declarations (SDFPrimitives.xml, sdftrace_primitive_proxies.cxx). -->
<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="SDFScene" class="vtkSDFSceneSource" label="SDF Scene">
      <Documentation short_help="An SDF scene from a JSON file or text.">
        Reads an SDF scene: SceneText (inline JSON) when it is not empty, else the JSON
        file FileName, else the embedded default scene. The text is a scene file
        (docs/scene-format.md) or a single node. The output is the SDF's box carrying its
        node tree as field data ("SDF", "SDFTime"); show it with the "SDF Surface"
        representation. When the SDF depends on time the source advertises a time range
        starting at the scene's "time" (and, with Number Of Time Steps above 1, time
        steps), so ParaView's animation starts there and drives its expressions.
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
        <Documentation>Time range of a time-dependent SDF. With Use Scene Time on (the
        default) the range advertised to the animation has this length and starts at the
        scene file's "time", so the animation opens on the scene as `sdftrace render`
        draws it; with it off, this range itself.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfTimeSteps" command="SetNumberOfTimeSteps"
        number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Time steps advertised across the range (0 or 1: the range only).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UseSceneTime" command="SetUseSceneTime" number_of_elements="1"
        default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Start the animation's time range at the scene file's "time", and
        use that time without an animation time.</Documentation>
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
      <!-- panel_visibility: paraview.simple makes no Python attribute of an
           information-only property hidden from the panel (except TimestepValues) -->
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
        <Documentation>The advertised time steps.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimeRange" information_only="1" panel_visibility="default">
        <TimeRangeInformationHelper/>
        <Documentation>The advertised time range.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="SDF"/>
        <!-- the output is the SDF's box: show the traced surface, not the box -->
        <RepresentationType view="RenderView" type="SDF Surface"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SDFSceneProps" class="vtkSDFScenePropsSource" label="SDF Scene Props">
      <Documentation short_help="The props (meshes) of an SDF scene file.">
        The props of a scene, read as `sdftrace render` reads them (vtkSDFScenePropsSource):
        a multiblock with one polydata per prop ("plane 0", "sphere 1", ...), each with
        field data PropColor, PropOpacity and PropType and the point scalars PropRGBA
        (colour and opacity; shown as they are with Map Scalars off). Scene Text, else
        File Name, else the embedded default scene, as for SDF Scene. sdftrace.show_scene
        shows them with their colours beside the SDF.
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
        <Documentation>Inline scene JSON; takes precedence over the file.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="SDF"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
