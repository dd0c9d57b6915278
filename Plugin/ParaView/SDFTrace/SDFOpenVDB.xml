<!-- OpenVDB level sets (used when SDFTrace is built with OpenVDB): a writer of the SDF
     that data carries, and the reader of .vdb level sets (an image of distances). -->
<ServerManagerConfiguration>
  <ProxyGroup name="writers">
    <!-- supports_parallel: the ranks (the writer's default Controller, the global one)
         share the leaves and rank 0 writes the file. -->
    <WriterProxy name="SDFOpenVDBWriter" class="vtkSDFOpenVDBWriter"
      label="SDF OpenVDB Level Set" supports_parallel="1">
      <Documentation short_help="Writes an SDF as an OpenVDB level set.">
        Writes the SDF the input carries as an OpenVDB narrow-band level set
        (vtkSDFOpenVDBWriter): one float grid, active within HalfWidth voxels of the surface.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataObject"/>
        </DataTypeDomain>
        <Documentation>Data carrying an SDF.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The .vdb file.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="VoxelSize" command="SetVoxelSize" number_of_elements="1"
        default_values="0.05">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Edge of a voxel, in world units.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HalfWidth" command="SetHalfWidth" number_of_elements="1"
        default_values="3">
        <DoubleRangeDomain name="range" min="1"/>
        <Documentation>Half width of the narrow band, in voxels.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="GridName" command="SetGridName" number_of_elements="1"
        default_values="sdf">
        <Documentation>Name of the grid in the file.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Compression" command="SetCompression" number_of_elements="1"
        default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None"/>
          <Entry value="1" text="Zip"/>
          <Entry value="2" text="Blosc"/>
        </EnumerationDomain>
        <Documentation>File compression.</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="LeafCount" command="GetLeafCount" information_only="1"
        number_of_elements="1" default_values="0">
        <Documentation>Leaves of the last written grid.</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="LocalLeafCount" command="GetLocalLeafCount"
        information_only="1" number_of_elements="1" default_values="0">
        <Documentation>Leaves rank 0 built for the last grid (all of them on one rank).</Documentation>
      </IdTypeVectorProperty>
      <Hints>
        <WriterFactory extensions="vdb" file_description="SDF as an OpenVDB level set"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>

  <ProxyGroup name="sources">
    <SourceProxy name="SDFOpenVDBReader" class="vtkSDFOpenVDBReader"
      label="SDF OpenVDB Level Set Reader">
      <Documentation short_help="Reads an OpenVDB level set (.vdb).">
        Reads a float level-set grid of a .vdb file into an image of distances over its
        active voxels (vtkSDFOpenVDBReader), point data Distance.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The .vdb file.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="GridName" command="SetGridName" number_of_elements="1"
        default_values="">
        <Documentation>The grid to read (empty: the first level set).</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="vdb" file_description="OpenVDB level set (SDFTrace)"/>
        <!-- the image carries its SDF (a grid node): show the traced surface -->
        <RepresentationType view="RenderView" type="SDF Surface"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
