<!-- The "SDF Surface" representation: data carrying an SDF in its field data (the
     SDF sources and filters, or any data with an "SDF" string array) is sphere-traced by
     vtkSDFMapper within ParaView's view, with its camera, lights and other data. -->
<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <RepresentationProxy name="SDFSurfaceRepresentation" class="vtkSDFSurfaceRepresentation"
      processes="client|renderserver|dataserver" base_proxygroup="representations"
      base_proxyname="SurfaceRepresentation">
      <Documentation>
        The Surface representation with its mapper replaced by vtkSDFSurfaceMapper: the
        SDF the data carries is sphere-traced instead of drawing the data's cells.
      </Documentation>
      <IntVectorProperty name="SDFColoring" label="SDF Coloring" command="SetSDFColoring"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Solid"/>
          <Entry value="1" text="Nodes"/>
          <Entry value="2" text="Steps"/>
        </EnumerationDomain>
        <Documentation>Solid: the representation's colour and material; Nodes: the nodes'
        own colours following the CSG; Steps: the number of tracing steps per pixel.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SDFMaximumSteps" label="SDF Maximum Steps"
        command="SetSDFMaximumSteps" number_of_elements="1" default_values="256">
        <IntRangeDomain name="range" min="1" max="4096"/>
        <Documentation>Step cap per ray.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SDFPixelTolerance" label="SDF Pixel Tolerance"
        command="SetSDFPixelTolerance" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0.0001" max="10"/>
        <Documentation>Hit tolerance as a fraction of a pixel's footprint.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SDFInlineConstants" label="SDF Inline Constants"
        command="SetSDFInlineConstants" number_of_elements="1" default_values="0"
        panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Compile the SDF's constant values into the tracing shader: faster
          frames (animations, batch renders), but every parameter edit rebuilds the
          shader.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SDFShadows" label="SDF Shadows" command="SetSDFShadows"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Soft shadows of the SDF toward each light but the headlight.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SDFShadowSoftness" label="SDF Shadow Softness"
        command="SetSDFShadowSoftness" number_of_elements="1" default_values="8">
        <DoubleRangeDomain name="range" min="0.5" max="256"/>
        <Documentation>Penumbra sharpness (larger is harder).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SDFAmbientOcclusion" label="SDF Ambient Occlusion"
        command="SetSDFAmbientOcclusion" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Ambient occlusion from the SDF.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SDFAmbientOcclusionScale" label="SDF Ambient Occlusion Scale"
        command="SetSDFAmbientOcclusionScale" number_of_elements="1" default_values="0.03">
        <DoubleRangeDomain name="range" min="0.00001" max="1"/>
        <Documentation>Reach of the occlusion samples, a fraction of the bounds' diagonal.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SDFColorRange" label="SDF Color Range"
        command="SetSDFColorRange" number_of_elements="2" default_values="0 0">
        <Documentation>Range of the steps mapped through the lookup table (empty: 0 to the
        step cap).</Documentation>
      </DoubleVectorProperty>
    </RepresentationProxy>

    <Extension name="GeometryRepresentation">
      <Documentation>Adds the "SDF Surface" representation type.</Documentation>
      <RepresentationType subproxy="SDFSurfaceRepresentation" text="SDF Surface"
        subtype="Surface"/>
      <SubProxy>
        <Proxy name="SDFSurfaceRepresentation" proxygroup="representations"
          proxyname="SDFSurfaceRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
          <Exception name="Representation"/>
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="SDF Surface">
            <Property name="SDFColoring"/>
            <Property name="SDFMaximumSteps"/>
            <Property name="SDFPixelTolerance"/>
            <Property name="SDFShadows"/>
            <Property name="SDFInlineConstants"/>
            <Property name="SDFShadowSoftness"/>
            <Property name="SDFAmbientOcclusion"/>
            <Property name="SDFAmbientOcclusionScale"/>
            <Property name="SDFColorRange"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                property="Representation" value="SDF Surface"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>

    <Extension name="UnstructuredGridRepresentation">
      <Documentation>Adds the "SDF Surface" representation type.</Documentation>
      <RepresentationType subproxy="SDFSurfaceRepresentation" text="SDF Surface"
        subtype="Surface"/>
      <SubProxy>
        <Proxy name="SDFSurfaceRepresentation" proxygroup="representations"
          proxyname="SDFSurfaceRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
          <Exception name="Representation"/>
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="SDF Surface">
            <Property name="SDFColoring"/>
            <Property name="SDFMaximumSteps"/>
            <Property name="SDFPixelTolerance"/>
            <Property name="SDFShadows"/>
            <Property name="SDFInlineConstants"/>
            <Property name="SDFShadowSoftness"/>
            <Property name="SDFAmbientOcclusion"/>
            <Property name="SDFAmbientOcclusionScale"/>
            <Property name="SDFColorRange"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                property="Representation" value="SDF Surface"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>

    <Extension name="UniformGridRepresentation">
      <Documentation>Adds the "SDF Surface" representation type to images that carry an SDF (a .vdb import).</Documentation>
      <RepresentationType subproxy="SDFSurfaceRepresentation" text="SDF Surface"
        subtype="Surface"/>
      <SubProxy>
        <Proxy name="SDFSurfaceRepresentation" proxygroup="representations"
          proxyname="SDFSurfaceRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
          <Exception name="Representation"/>
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="SDF Surface">
            <Property name="SDFColoring"/>
            <Property name="SDFMaximumSteps"/>
            <Property name="SDFPixelTolerance"/>
            <Property name="SDFShadows"/>
            <Property name="SDFInlineConstants"/>
            <Property name="SDFShadowSoftness"/>
            <Property name="SDFAmbientOcclusion"/>
            <Property name="SDFAmbientOcclusionScale"/>
            <Property name="SDFColorRange"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                property="Representation" value="SDF Surface"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
