<PlusConfiguration version="2.3">
  <DataCollection StartupDelaySec="1.0">
    <DeviceSet Name="bifurc: simulated freehand N-wire calibration" Description="Written by bifurc calibrate (docs/calibration.md)" />
  </DataCollection>
  <CoordinateDefinitions>
    <Transform From="Phantom" To="Reference"
      Matrix="
        1 0 0 60
        0 1 0 0
        0 0 1 -10
        0 0 0 1" />
    <Transform From="TransducerOriginPixel" To="TransducerOrigin"
      Matrix="
        0.1484375 0 0 0
        0 0.1953125 0 0
        0 0 0.171875 0
        0 0 0 1" />
  </CoordinateDefinitions>
  <Segmentation ApproximateSpacingMmPerPixel="0.1484375" />
  <PhantomDefinition>
    <Description Name="bifurc" Type="Multi-N" Version="1.0" />
    <Geometry>
      <Pattern Type="NWire">
        <Wire Name="n1_left" EndPointFront="-15 -20 -15" EndPointBack="-15 20 -15" />
        <Wire Name="n1_diagonal" EndPointFront="10 -20 -15" EndPointBack="-10 20 -15" />
        <Wire Name="n1_right" EndPointFront="15 -20 -15" EndPointBack="15 20 -15" />
      </Pattern>
      <Pattern Type="NWire">
        <Wire Name="n2_left" EndPointFront="-15 -20 -25" EndPointBack="-15 20 -25" />
        <Wire Name="n2_diagonal" EndPointFront="-10 -20 -25" EndPointBack="10 20 -25" />
        <Wire Name="n2_right" EndPointFront="15 -20 -25" EndPointBack="15 20 -25" />
      </Pattern>
      <Pattern Type="NWire">
        <Wire Name="n3_left" EndPointFront="-15 -20 -35" EndPointBack="-15 20 -35" />
        <Wire Name="n3_diagonal" EndPointFront="10 -20 -35" EndPointBack="-10 20 -35" />
        <Wire Name="n3_right" EndPointFront="15 -20 -35" EndPointBack="15 20 -35" />
      </Pattern>
    </Geometry>
  </PhantomDefinition>
  <vtkPlusProbeCalibrationAlgo ImageCoordinateFrame="Image" ProbeCoordinateFrame="Probe"
    PhantomCoordinateFrame="Phantom" ReferenceCoordinateFrame="Reference" />
</PlusConfiguration>
