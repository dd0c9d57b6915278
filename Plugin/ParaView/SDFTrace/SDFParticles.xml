<!-- Balls simulated against an SDF (SDFTrace::Particles' vtkSDFParticleFilter: the SDF on
     port 0, the optional seeds on port 1). The output advertises its time steps,
     so ParaView's animation steps the simulation. Under MPI each rank simulates its share
     of the balls. -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SDFParticles" class="vtkSDFParticleFilter" label="SDF Particles">
      <Documentation short_help="Balls falling and bouncing on an SDF.">
        Balls that fall under gravity, bounce off and rest on the SDF the input carries
        (vtkSDFParticleFilter): one point and one vertex per ball, point arrays Velocity,
        Radius and Id. Without seed points the emitter places Number Of Particles balls
        in the emitter box (or ball). Time steps 0, Time Step, 2 Time Step, ... are
        advertised to the animation; going back in time restarts from a checkpoint.
        Under MPI (pvbatch, pvserver) each rank simulates its share of the balls
        (about 1/N of them); together they are the one-rank balls.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataObject"/>
        </DataTypeDomain>
        <Documentation>Data carrying the SDF (SDF sources and filters).</Documentation>
      </InputProperty>
      <InputProperty name="Seeds" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Hints><Optional/></Hints>
        <Documentation>Seed points (optional), with optional Velocity and Radius arrays.</Documentation>
      </InputProperty>
      <IdTypeVectorProperty name="NumberOfParticles" command="SetNumberOfParticles"
        number_of_elements="1" default_values="1000">
        <Documentation>Balls placed by the emitter when there are no seeds.</Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="EmitterShape" command="SetEmitterShape" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Box"/>
          <Entry value="1" text="Sphere"/>
        </EnumerationDomain>
        <Documentation>Where the emitter places the balls.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="EmitterBounds" command="SetEmitterBounds"
        number_of_elements="6" default_values="-1 1 1 2 -1 1">
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="EmitterShape" value="0"/></Hints>
        <Documentation>The emitter box (x0 x1 y0 y1 z0 z1).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EmitterCenter" command="SetEmitterCenter"
        number_of_elements="3" default_values="0 1.5 0">
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="EmitterShape" value="1"/></Hints>
        <Documentation>Centre of the emitter ball.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EmitterRadius" command="SetEmitterRadius"
        number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="EmitterShape" value="1"/></Hints>
        <Documentation>Radius of the emitter ball.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RadiusRange" command="SetRadiusRange" number_of_elements="2"
        default_values="0.05 0.05">
        <DoubleRangeDomain name="range" min="0 0"/>
        <Documentation>Radii of the balls, uniform in this range.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RandomSeed" command="SetRandomSeed" number_of_elements="1"
        default_values="1">
        <Documentation>Seed of the emitter's random numbers.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="InitialVelocity" command="SetInitialVelocity"
        number_of_elements="3" default_values="0 0 0">
        <Documentation>Velocity of emitted balls and of seeds without Velocity.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Gravity" command="SetGravity" number_of_elements="3"
        default_values="0 -9.81 0">
        <Documentation>Acceleration of every ball.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfTimeSteps" command="SetNumberOfTimeSteps"
        number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Time steps advertised after the initial state.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimeStep" command="SetTimeStep" number_of_elements="1"
        default_values="0.016666666666666666">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Length of one time step (the output's time spacing).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SubSteps" command="SetSubSteps" number_of_elements="1"
        default_values="4">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Sub-steps per time step.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Restitution" command="SetRestitution" number_of_elements="1"
        default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Fraction of the normal velocity kept by a bounce.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Friction" command="SetFriction" number_of_elements="1"
        default_values="0.3">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Coulomb friction coefficient.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Damping" command="SetDamping" number_of_elements="1"
        default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Linear drag rate in 1/s.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PushOutIterations" command="SetPushOutIterations"
        number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Push-out passes per sub-step (concave corners).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UseGPU" command="SetUseGPU" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>GPU ping-pong textures (on) or the multithreaded CPU reference (off).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AnimateSDF" command="SetAnimateSDF" number_of_elements="1"
        default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Time-dependent SDF parameters follow the simulation time.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SDFTimeOffset" command="SetSDFTimeOffset"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <Documentation>SDF time at simulation time 0 (with Animate SDF).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CheckpointInterval" command="SetCheckpointInterval"
        number_of_elements="1" default_values="10" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Steps between checkpoints kept for going back in time (0: none).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
        <Documentation>The advertised time steps.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimeRange" information_only="1" panel_visibility="default">
        <TimeRangeInformationHelper/>
        <Documentation>The advertised time range.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="SDF"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
