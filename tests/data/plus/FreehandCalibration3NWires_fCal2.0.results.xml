<ProbeCalibrationResult version="2.0">
  <CalibrationResults>
    <Transform From="Image" To="Probe"
      Matrix="
        -0.000519165	0.0744587	0.000837223	11.2137
        -0.0803067	-6.68987e-005	0.00174527	48.4162
        0.00181709	-0.000804192	0.0773718	-0.398993
        0	0	0	1"
      />
  </CalibrationResults>
  <ErrorReport>
    <ReprojectionError3DStatistics ValidationMeanMm="0.539932" ValidationStdDevMm="0.223536" CalibrationMeanMm="0.479116" CalibrationStdDevMm="0.22656"/>
    <ReprojectionError2DStatistics>
      <Wire Name="7:G1_g1" ValidationMeanPx="3.76608 0.507533" ValidationStdDevPx="4.60637 1.94084" CalibrationMeanPx="4.06465 0.914865" CalibrationStdDevPx="4.15228 2.37901"/>
      <Wire Name="8:L1_h1" ValidationMeanPx="-2.24858 -0.483574" ValidationStdDevPx="4.35077 1.80755" CalibrationMeanPx="-0.766792 -0.102771" CalibrationStdDevPx="4.38337 1.97441"/>
      <Wire Name="9:M1_m1" ValidationMeanPx="-3.8441 2.31486" ValidationStdDevPx="4.22766 2.46426" CalibrationMeanPx="-4.99292 2.61808" CalibrationStdDevPx="4.31832 2.18796"/>
      <Wire Name="4:G3_g3" ValidationMeanPx="5.61379 -4.50138" ValidationStdDevPx="4.62272 1.62898" CalibrationMeanPx="5.66644 -4.04393" CalibrationStdDevPx="4.4239 2.07239"/>
      <Wire Name="5:H3_l3" ValidationMeanPx="1.39303 0.350067" ValidationStdDevPx="3.74148 1.798" CalibrationMeanPx="1.08878 -0.214254" CalibrationStdDevPx="3.27812 2.19571"/>
      <Wire Name="6:M3_m3" ValidationMeanPx="-1.42348 4.19575" ValidationStdDevPx="4.96621 2.01555" CalibrationMeanPx="-3.31016 3.89845" CalibrationStdDevPx="4.02166 2.12192"/>
      <Wire Name="1:H5_h5" ValidationMeanPx="1.05653 -0.302302" ValidationStdDevPx="4.0291 1.83943" CalibrationMeanPx="2.22232 0.141502" CalibrationStdDevPx="4.53145 2.12241"/>
      <Wire Name="2:L5_i5" ValidationMeanPx="-2.48513 -0.65625" ValidationStdDevPx="4.22578 1.88789" CalibrationMeanPx="-0.922811 -0.188804" CalibrationStdDevPx="5.15121 2.02239"/>
      <Wire Name="3:M5_m5" ValidationMeanPx="-2.28536 -1.34263" ValidationStdDevPx="5.02972 2.00435" CalibrationMeanPx="-3.45283 -1.03977" CalibrationStdDevPx="4.90565 2.45244"/>
    </ReprojectionError2DStatistics>
    <ValidationData>
      <Frame Index="0" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="605.737 191.888 0"/>
          <Point WireName="8:L1_h1" Position="436.207 181.136 0"/>
          <Point WireName="9:M1_m1" Position="222.634 173.315 0"/>
          <Point WireName="4:G3_g3" Position="600.78 319.851 0"/>
          <Point WireName="5:H3_l3" Position="384.833 313.636 0"/>
          <Point WireName="6:M3_m3" Position="218.503 308.323 0"/>
          <Point WireName="1:H5_h5" Position="528.147 454.903 0"/>
          <Point WireName="2:L5_i5" Position="385.572 448.287 0"/>
          <Point WireName="3:M5_m5" Position="210.498 438.047 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.380907"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.237173"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.148754"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="3.95676 -1.03224"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-2.68373 -1.38974"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-6.20488 4.19208"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="5.6323 -7.14354"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.11246 -0.00925193"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-3.70332 5.12498"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="1.78888 -2.20046"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-1.81767 0.050952"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-5.07516 0.774938"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2588.14" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2588.141729"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="1" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="603.236 197.223 0"/>
          <Point WireName="8:L1_h1" Position="434.773 185.15 0"/>
          <Point WireName="9:M1_m1" Position="220.983 175.957 0"/>
          <Point WireName="4:G3_g3" Position="596.926 325.111 0"/>
          <Point WireName="5:H3_l3" Position="381.179 316.656 0"/>
          <Point WireName="6:M3_m3" Position="216.449 311.538 0"/>
          <Point WireName="1:H5_h5" Position="524.852 459.053 0"/>
          <Point WireName="2:L5_i5" Position="384.404 451.251 0"/>
          <Point WireName="3:M5_m5" Position="208.562 441.372 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.614816"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.169918"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.338251"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="1.86576 1.61876"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-5.74659 -0.200433"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.44461 4.12675"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="2.17837 -4.5639"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-2.11597 0.460266"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-5.356 5.63677"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-1.11568 -0.730512"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-4.39718 0.210873"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-6.62026 1.39979"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2588.22" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2588.219471"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="2" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="600.337 201.664 0"/>
          <Point WireName="8:L1_h1" Position="435.514 189.344 0"/>
          <Point WireName="9:M1_m1" Position="219.783 178.576 0"/>
          <Point WireName="4:G3_g3" Position="594.251 329.162 0"/>
          <Point WireName="5:H3_l3" Position="376.355 321.525 0"/>
          <Point WireName="6:M3_m3" Position="214.538 314.66 0"/>
          <Point WireName="1:H5_h5" Position="521.672 464.215 0"/>
          <Point WireName="2:L5_i5" Position="382.22 456.112 0"/>
          <Point WireName="3:M5_m5" Position="207.073 444.414 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.606081"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.125066"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.620543"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="3.96414 0.57292"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-2.93585 -1.05958"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-3.72255 2.71783"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="4.95405 -5.96746"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.44362 0.903543"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-1.89192 4.76408"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="1.59497 -0.747779"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-3.05221 0.271726"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-2.28096 0.478691"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2588.3" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2588.297186"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="3" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="599.025 203.994 0"/>
          <Point WireName="8:L1_h1" Position="433.282 191.772 0"/>
          <Point WireName="9:M1_m1" Position="218.466 181.008 0"/>
          <Point WireName="4:G3_g3" Position="592.733 331.524 0"/>
          <Point WireName="5:H3_l3" Position="373.526 323.642 0"/>
          <Point WireName="6:M3_m3" Position="212.118 317.266 0"/>
          <Point WireName="1:H5_h5" Position="519.728 466.428 0"/>
          <Point WireName="2:L5_i5" Position="379.753 458.093 0"/>
          <Point WireName="3:M5_m5" Position="204.802 446.593 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.585206"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.273041"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.573089"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="1.90549 0.124173"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-4.8349 -1.34706"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.78487 2.34892"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="2.68166 -6.38598"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-3.22794 0.153948"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-5.06452 4.56744"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-1.11165 -1.32028"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-5.42581 -0.482702"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-5.31288 -0.145457"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2588.38" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2588.375057"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="4" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="598.435 206.464 0"/>
          <Point WireName="8:L1_h1" Position="433.454 193.618 0"/>
          <Point WireName="9:M1_m1" Position="217.37 183.466 0"/>
          <Point WireName="4:G3_g3" Position="591.732 334.292 0"/>
          <Point WireName="5:H3_l3" Position="372.088 325.309 0"/>
          <Point WireName="6:M3_m3" Position="211.209 319.306 0"/>
          <Point WireName="1:H5_h5" Position="518.857 468.962 0"/>
          <Point WireName="2:L5_i5" Position="379.995 459.932 0"/>
          <Point WireName="3:M5_m5" Position="203.798 448.378 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.725763"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.115606"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.637075"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="3.06451 1.61042"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-4.80628 -0.418653"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.15616 4.2826"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="3.57236 -4.5892"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.796519 1.24941"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-4.10664 6.09439"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.0474224 0.330658"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-4.7498 0.530929"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-4.30713 1.13897"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2588.45" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2588.453557"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="5" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="597.788 208.744 0"/>
          <Point WireName="8:L1_h1" Position="436.551 196.214 0"/>
          <Point WireName="9:M1_m1" Position="214.501 187.311 0"/>
          <Point WireName="4:G3_g3" Position="590.429 337.463 0"/>
          <Point WireName="5:H3_l3" Position="367.089 328.018 0"/>
          <Point WireName="6:M3_m3" Position="209.132 321.982 0"/>
          <Point WireName="1:H5_h5" Position="517.829 471.645 0"/>
          <Point WireName="2:L5_i5" Position="380.422 463.224 0"/>
          <Point WireName="3:M5_m5" Position="200.603 450.69 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.437776"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.407453"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.632402"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="0.52152 0.0782144"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-5.53828 -1.69073"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-9.9316 4.49939"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="0.429357 -5.22507"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-5.64113 0.396076"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-8.03293 5.14774"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-2.76322 -0.756235"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-7.69399 0.00910474"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-9.29438 -0.166517"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2588.53" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2588.531171"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="6" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="596.526 211.704 0"/>
          <Point WireName="8:L1_h1" Position="439.218 198.443 0"/>
          <Point WireName="9:M1_m1" Position="216.314 189.623 0"/>
          <Point WireName="4:G3_g3" Position="590.035 340.225 0"/>
          <Point WireName="5:H3_l3" Position="366.832 330.034 0"/>
          <Point WireName="6:M3_m3" Position="210.641 324.249 0"/>
          <Point WireName="1:H5_h5" Position="517.601 473.995 0"/>
          <Point WireName="2:L5_i5" Position="383.079 465.414 0"/>
          <Point WireName="3:M5_m5" Position="201.628 453.036 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.276819"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.0460295"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.303998"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="2.61587 -0.334708"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.39688 -2.66914"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-4.80051 4.15633"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="3.61447 -5.81982"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.42903 -0.390476"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-2.98397 4.77574"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.802673 -1.62758"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-2.7561 -0.873917"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-4.5071 -0.442997"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2588.61" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2588.609500"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="7" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="597.077 213.457 0"/>
          <Point WireName="8:L1_h1" Position="441.598 199.88 0"/>
          <Point WireName="9:M1_m1" Position="216.948 189.311 0"/>
          <Point WireName="4:G3_g3" Position="590.578 342.168 0"/>
          <Point WireName="5:H3_l3" Position="366.673 330.29 0"/>
          <Point WireName="6:M3_m3" Position="210.88 323.709 0"/>
          <Point WireName="1:H5_h5" Position="517.997 475.443 0"/>
          <Point WireName="2:L5_i5" Position="385.119 465.854 0"/>
          <Point WireName="3:M5_m5" Position="201.184 453.097 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.432793"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.440178"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.556475"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-0.84891 -0.14356"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.98506 -2.54136"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-8.20686 2.70907"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="0.274272 -5.4306"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-5.64939 -1.52115"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-6.65295 3.10862"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-2.55655 -1.65412"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-3.49705 -1.68737"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-8.72798 -1.50144"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2588.69" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2588.687186"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="8" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="596.834 214.397 0"/>
          <Point WireName="8:L1_h1" Position="443.615 201.102 0"/>
          <Point WireName="9:M1_m1" Position="218.397 188.84 0"/>
          <Point WireName="4:G3_g3" Position="589.773 343.004 0"/>
          <Point WireName="5:H3_l3" Position="365.14 330.429 0"/>
          <Point WireName="6:M3_m3" Position="212.324 322.796 0"/>
          <Point WireName="1:H5_h5" Position="517.534 476.09 0"/>
          <Point WireName="2:L5_i5" Position="387.822 466.441 0"/>
          <Point WireName="3:M5_m5" Position="201.754 452.172 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.283966"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.187503"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.323587"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="0.541919 0.509033"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-2.93251 -1.76941"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.14544 2.37516"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="1.23467 -4.87141"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.820899 -1.07124"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-3.46463 2.3445"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-1.12449 -1.20131"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-2.52405 -1.41004"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-6.28024 -2.26645"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2588.77" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2588.765586"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="9" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="598.333 214.103 0"/>
          <Point WireName="8:L1_h1" Position="445.856 201.102 0"/>
          <Point WireName="9:M1_m1" Position="218.993 188.444 0"/>
          <Point WireName="4:G3_g3" Position="590.808 342.452 0"/>
          <Point WireName="5:H3_l3" Position="363.528 330.077 0"/>
          <Point WireName="6:M3_m3" Position="212.678 322.272 0"/>
          <Point WireName="1:H5_h5" Position="518.354 475.364 0"/>
          <Point WireName="2:L5_i5" Position="388.396 466.175 0"/>
          <Point WireName="3:M5_m5" Position="202.797 451.514 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.203774"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.22758"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.226469"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="2.09025 -0.439776"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.11484 -2.23133"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-4.53188 1.88936"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="2.49551 -6.06592"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.88572 -1.70288"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-2.91643 1.7425"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.0912547 -2.4638"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-1.76151 -2.03327"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-4.86767 -2.99027"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2588.84" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2588.843171"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="10" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="599.559 213.795 0"/>
          <Point WireName="8:L1_h1" Position="446.297 200.921 0"/>
          <Point WireName="9:M1_m1" Position="218.743 188.054 0"/>
          <Point WireName="4:G3_g3" Position="592.713 341.938 0"/>
          <Point WireName="5:H3_l3" Position="362.366 329.173 0"/>
          <Point WireName="6:M3_m3" Position="211.853 321.43 0"/>
          <Point WireName="1:H5_h5" Position="519.139 475.074 0"/>
          <Point WireName="2:L5_i5" Position="388.226 465.536 0"/>
          <Point WireName="3:M5_m5" Position="201.659 450.673 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.669986"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.293895"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.619052"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="0.538655 3.22741"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-6.46006 1.20892"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.53018 5.15079"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="1.52469 -2.6107"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-3.01311 1.38277"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-6.58871 4.54504"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-2.09374 1.1543"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-7.15698 0.956369"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-8.95075 -0.193133"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2588.92" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2588.921114"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="11" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="598.127 214.883 0"/>
          <Point WireName="8:L1_h1" Position="444.571 202.741 0"/>
          <Point WireName="9:M1_m1" Position="215.889 191.328 0"/>
          <Point WireName="4:G3_g3" Position="591.43 342.67 0"/>
          <Point WireName="5:H3_l3" Position="359.344 331.305 0"/>
          <Point WireName="6:M3_m3" Position="209.146 323.453 0"/>
          <Point WireName="1:H5_h5" Position="516.478 476.84 0"/>
          <Point WireName="2:L5_i5" Position="385.313 467.834 0"/>
          <Point WireName="3:M5_m5" Position="199.536 452.888 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.406414"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.561413"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.453715"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="0.286061 1.51743"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-5.20112 1.10775"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-9.31333 7.48814"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="2.00494 -4.63926"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-6.58412 1.70448"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-7.64073 5.67042"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-2.4251 0.508876"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-5.81415 1.6265"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-8.83514 1.16196"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2589" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2588.998957"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="12" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="595.967 218.865 0"/>
          <Point WireName="8:L1_h1" Position="443.51 205.794 0"/>
          <Point WireName="9:M1_m1" Position="213.13 192.583 0"/>
          <Point WireName="4:G3_g3" Position="589.231 346.618 0"/>
          <Point WireName="5:H3_l3" Position="356.958 333.644 0"/>
          <Point WireName="6:M3_m3" Position="204.693 324.918 0"/>
          <Point WireName="1:H5_h5" Position="513.888 480.361 0"/>
          <Point WireName="2:L5_i5" Position="382.7 470.358 0"/>
          <Point WireName="3:M5_m5" Position="194.702 454.428 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.753187"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.491107"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.658854"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="0.106414 1.1911"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-8.1215 -0.0486663"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-10.1337 5.47416"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="2.1233 -4.98062"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-3.39853 0.646153"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-9.81834 3.88438"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-2.36747 -0.0681066"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-8.1313 0.217434"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-11.0556 -0.530343"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2589.08" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2589.077443"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="13" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="592.333 222.389 0"/>
          <Point WireName="8:L1_h1" Position="441.812 208.353 0"/>
          <Point WireName="9:M1_m1" Position="212.607 193.581 0"/>
          <Point WireName="4:G3_g3" Position="584.751 350.282 0"/>
          <Point WireName="5:H3_l3" Position="355.136 335.583 0"/>
          <Point WireName="6:M3_m3" Position="203.415 325.794 0"/>
          <Point WireName="1:H5_h5" Position="510.182 483.665 0"/>
          <Point WireName="2:L5_i5" Position="380.531 472.495 0"/>
          <Point WireName="3:M5_m5" Position="193.478 455.231 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.560703"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.317602"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.252119"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="2.5888 -1.73966"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.39066 -2.76884"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-4.73663 2.96191"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="4.68475 -7.70586"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.920154 -2.08201"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-4.24979 1.31544"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="1.86143 -2.59735"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-1.57763 -2.41082"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-4.50861 -3.10672"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2589.16" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2589.155171"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="14" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="591.852 223.79 0"/>
          <Point WireName="8:L1_h1" Position="438.534 210.676 0"/>
          <Point WireName="9:M1_m1" Position="207.609 196.145 0"/>
          <Point WireName="4:G3_g3" Position="583.942 351.396 0"/>
          <Point WireName="5:H3_l3" Position="354.144 338.273 0"/>
          <Point WireName="6:M3_m3" Position="198.985 329.043 0"/>
          <Point WireName="1:H5_h5" Position="508.169 485.268 0"/>
          <Point WireName="2:L5_i5" Position="376.564 474.872 0"/>
          <Point WireName="3:M5_m5" Position="191.026 457 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.418707"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.418589"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.360645"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="1.17037 0.741956"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-5.38114 0.578194"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-10.6299 5.96064"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="2.74981 -5.54794"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-3.69577 1.03697"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-9.76422 4.96247"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-1.45951 -0.0956274"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-4.62548 0.840867"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-8.23312 -0.977973"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2589.23" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2589.233529"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="15" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="587.859 229.162 0"/>
          <Point WireName="8:L1_h1" Position="436.102 212.489 0"/>
          <Point WireName="9:M1_m1" Position="205.436 196.523 0"/>
          <Point WireName="4:G3_g3" Position="579.566 356.295 0"/>
          <Point WireName="5:H3_l3" Position="354.271 340.278 0"/>
          <Point WireName="6:M3_m3" Position="196.782 329.491 0"/>
          <Point WireName="1:H5_h5" Position="504.078 488.826 0"/>
          <Point WireName="2:L5_i5" Position="372.993 476.458 0"/>
          <Point WireName="3:M5_m5" Position="184.703 459.241 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.38338"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.718357"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.467517"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="0.358098 3.59542"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-5.03025 0.834692"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-9.76858 6.34302"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="2.36669 -3.11064"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.194653 2.08037"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-8.12236 5.47261"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-0.77209 1.47916"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-3.22884 1.33769"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-9.90014 1.38276"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2589.31" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2589.311629"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="16" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="585.219 231.948 0"/>
          <Point WireName="8:L1_h1" Position="432.518 214.697 0"/>
          <Point WireName="9:M1_m1" Position="204.713 196.909 0"/>
          <Point WireName="4:G3_g3" Position="576.386 359.556 0"/>
          <Point WireName="5:H3_l3" Position="352.946 342.269 0"/>
          <Point WireName="6:M3_m3" Position="195.314 329.849 0"/>
          <Point WireName="1:H5_h5" Position="500.371 491.539 0"/>
          <Point WireName="2:L5_i5" Position="369.366 478.415 0"/>
          <Point WireName="3:M5_m5" Position="183.083 460 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.454035"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.573166"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.847366"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-2.38763 2.53437"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-6.32135 -0.354623"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-10.6204 3.43378"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-0.722923 -3.70384"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-3.82999 0.27987"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-9.52205 2.5273"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-4.1948 0.423589"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-4.2262 -0.0563115"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-11.2548 -1.16706"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2589.39" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2589.390071"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="17" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="584.832 232.767 0"/>
          <Point WireName="8:L1_h1" Position="431.402 215.406 0"/>
          <Point WireName="9:M1_m1" Position="204.717 197.072 0"/>
          <Point WireName="4:G3_g3" Position="575.624 360.124 0"/>
          <Point WireName="5:H3_l3" Position="350.938 342.471 0"/>
          <Point WireName="6:M3_m3" Position="195.165 330.298 0"/>
          <Point WireName="1:H5_h5" Position="499.113 491.883 0"/>
          <Point WireName="2:L5_i5" Position="368.129 478.911 0"/>
          <Point WireName="3:M5_m5" Position="181.467 459 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.431752"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.224923"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.568416"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="2.53906 3.08488"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.05713 0.353788"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.35237 4.22479"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="4.11446 -3.37339"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.562179 0.855903"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-4.11996 3.63472"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.425607 0.708775"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-0.278827 0.628465"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-7.03385 -1.479"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2589.47" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2589.467886"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="18" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="585.37 232.72 0"/>
          <Point WireName="8:L1_h1" Position="433.114 216.401 0"/>
          <Point WireName="9:M1_m1" Position="204.104 198.375 0"/>
          <Point WireName="4:G3_g3" Position="576.665 359.883 0"/>
          <Point WireName="5:H3_l3" Position="349.499 343.249 0"/>
          <Point WireName="6:M3_m3" Position="193.98 331.277 0"/>
          <Point WireName="1:H5_h5" Position="500.066 492.868 0"/>
          <Point WireName="2:L5_i5" Position="369.034 479.757 0"/>
          <Point WireName="3:M5_m5" Position="182.448 460.066 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.5927"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.536584"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.453045"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-0.481614 2.36005"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-7.06948 0.51129"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-9.55773 4.98835"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="1.62976 -4.28914"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-2.22225 1.2612"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-8.86565 4.07851"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-2.12203 1.04601"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-4.54971 0.710878"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-9.58187 -0.94475"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2589.55" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2589.546357"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="19" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="583.909 233.133 0"/>
          <Point WireName="8:L1_h1" Position="434.615 217.355 0"/>
          <Point WireName="9:M1_m1" Position="202.229 199.523 0"/>
          <Point WireName="4:G3_g3" Position="575.794 360.917 0"/>
          <Point WireName="5:H3_l3" Position="345.345 344.115 0"/>
          <Point WireName="6:M3_m3" Position="192.252 331.882 0"/>
          <Point WireName="1:H5_h5" Position="498.645 493.466 0"/>
          <Point WireName="2:L5_i5" Position="368.488 480.744 0"/>
          <Point WireName="3:M5_m5" Position="178.599 461.909 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.635753"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.69783"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.845698"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-3.21784 5.07833"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-8.17379 3.38382"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-12.6583 7.78888"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-0.723815 -0.964188"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-6.42119 4.16428"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-12.0265 6.32226"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-5.22373 3.81233"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-7.89379 3.53004"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-15.071 2.52328"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2589.62" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2589.624300"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="20" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="581.911 234.857 0"/>
          <Point WireName="8:L1_h1" Position="436.076 218.713 0"/>
          <Point WireName="9:M1_m1" Position="203.304 199.774 0"/>
          <Point WireName="4:G3_g3" Position="572.742 363.033 0"/>
          <Point WireName="5:H3_l3" Position="345.216 345.756 0"/>
          <Point WireName="6:M3_m3" Position="193.534 333.775 0"/>
          <Point WireName="1:H5_h5" Position="497.404 495.104 0"/>
          <Point WireName="2:L5_i5" Position="370.056 482.245 0"/>
          <Point WireName="3:M5_m5" Position="181.468 463.353 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.237781"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.474625"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.419051"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-0.555574 0.985839"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.27187 -0.489213"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.06619 4.04088"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="1.44766 -4.60773"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.278615 1.25952"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-5.66446 4.27316"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-0.702393 0.0512121"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-1.49421 0.164018"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-6.55873 0.0825489"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2589.7" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2589.702786"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="21" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="582.975 237.35 0"/>
          <Point WireName="8:L1_h1" Position="436.71 220.317 0"/>
          <Point WireName="9:M1_m1" Position="201.447 199.793 0"/>
          <Point WireName="4:G3_g3" Position="573.22 364.516 0"/>
          <Point WireName="5:H3_l3" Position="342.722 347.844 0"/>
          <Point WireName="6:M3_m3" Position="192.038 334.266 0"/>
          <Point WireName="1:H5_h5" Position="497.542 497.213 0"/>
          <Point WireName="2:L5_i5" Position="370.348 484.342 0"/>
          <Point WireName="3:M5_m5" Position="178.986 464.656 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.451649"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.636631"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.50106"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-0.384737 1.25602"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-5.73261 -1.75717"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-9.72608 0.727118"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="0.685786 -5.37827"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.72978 0.640135"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-8.3099 1.39898"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-2.13525 -0.311056"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-4.4771 -0.760789"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-10.5365 -2.01148"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2589.78" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2589.780500"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="22" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="582.39 236.867 0"/>
          <Point WireName="8:L1_h1" Position="438.912 220.976 0"/>
          <Point WireName="9:M1_m1" Position="201.922 201.379 0"/>
          <Point WireName="4:G3_g3" Position="573.097 364.041 0"/>
          <Point WireName="5:H3_l3" Position="340.156 348.756 0"/>
          <Point WireName="6:M3_m3" Position="190.847 336.244 0"/>
          <Point WireName="1:H5_h5" Position="496.733 496.711 0"/>
          <Point WireName="2:L5_i5" Position="371.565 485.199 0"/>
          <Point WireName="3:M5_m5" Position="179.117 466.672 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.573045"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.912001"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.265782"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="1.48758 0.847431"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-4.93585 -1.05367"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-6.87081 3.34125"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="3.30233 -5.73183"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.38345 2.66527"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-6.83807 4.45227"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.0650758 -0.486384"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-3.5182 0.411948"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-7.46013 1.12656"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2589.86" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2589.859671"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="23" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="581.792 238.786 0"/>
          <Point WireName="8:L1_h1" Position="441.399 223.115 0"/>
          <Point WireName="9:M1_m1" Position="202.375 206.354 0"/>
          <Point WireName="4:G3_g3" Position="572.706 366.732 0"/>
          <Point WireName="5:H3_l3" Position="340.32 350.812 0"/>
          <Point WireName="6:M3_m3" Position="191.62 338.526 0"/>
          <Point WireName="1:H5_h5" Position="496.825 498.91 0"/>
          <Point WireName="2:L5_i5" Position="374.49 487.875 0"/>
          <Point WireName="3:M5_m5" Position="180.431 469.013 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.476107"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.11445"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.467498"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-1.65407 0.224979"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-6.09996 -1.81461"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-8.92013 5.1088"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="0.157143 -5.60542"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.9782 1.85886"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-8.77819 3.50469"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-2.80161 -0.983928"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-4.39221 0.0880388"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-9.07063 0.215414"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2589.94" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2589.937500"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="24" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="581.361 241.292 0"/>
          <Point WireName="8:L1_h1" Position="442.791 225.675 0"/>
          <Point WireName="9:M1_m1" Position="202.416 205.161 0"/>
          <Point WireName="4:G3_g3" Position="573.1 368.939 0"/>
          <Point WireName="5:H3_l3" Position="337.613 350.948 0"/>
          <Point WireName="6:M3_m3" Position="192.097 337.812 0"/>
          <Point WireName="1:H5_h5" Position="496.625 501.271 0"/>
          <Point WireName="2:L5_i5" Position="376.32 489.081 0"/>
          <Point WireName="3:M5_m5" Position="180.314 468.566 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.400219"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.809127"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.592413"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-2.07579 0.869732"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-5.51901 -1.13451"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-8.89893 2.22561"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="0.597255 -5.24212"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.616527 0.366238"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-8.28441 1.11663"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-2.92404 -0.422286"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-3.43691 -0.545171"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-9.13256 -1.88843"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2590.02" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2590.016057"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="25" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="581.418 241.137 0"/>
          <Point WireName="8:L1_h1" Position="443.072 225.52 0"/>
          <Point WireName="9:M1_m1" Position="201.783 205.048 0"/>
          <Point WireName="4:G3_g3" Position="572.973 368.797 0"/>
          <Point WireName="5:H3_l3" Position="333.906 350.368 0"/>
          <Point WireName="6:M3_m3" Position="191.896 338.776 0"/>
          <Point WireName="1:H5_h5" Position="496.019 500.594 0"/>
          <Point WireName="2:L5_i5" Position="377.155 488.918 0"/>
          <Point WireName="3:M5_m5" Position="180.344 469.067 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.640367"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.710001"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.606512"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-2.77185 3.49762"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-8.26392 1.22575"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-10.2724 4.78935"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-0.315927 -2.60289"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-2.84166 2.72889"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-9.25901 4.75801"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-4.34743 1.66489"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-5.19231 1.84376"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-9.91015 1.28903"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2590.09" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2590.093714"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="26" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="581.753 241.873 0"/>
          <Point WireName="8:L1_h1" Position="444.902 226.565 0"/>
          <Point WireName="9:M1_m1" Position="202.253 206.488 0"/>
          <Point WireName="4:G3_g3" Position="573.075 369.901 0"/>
          <Point WireName="5:H3_l3" Position="333.202 351.088 0"/>
          <Point WireName="6:M3_m3" Position="192.727 340.691 0"/>
          <Point WireName="1:H5_h5" Position="496.059 501.798 0"/>
          <Point WireName="2:L5_i5" Position="379.473 490.01 0"/>
          <Point WireName="3:M5_m5" Position="182.481 470.513 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.569754"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.649229"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.364901"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-0.501058 1.43949"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-6.20603 -0.48355"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.91347 4.02989"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="1.89634 -4.26319"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.380518 1.25086"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-6.3637 4.50214"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-2.02946 0.231982"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-2.18113 0.327743"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-5.53412 0.59393"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2590.17" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2590.171729"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="27" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="581.659 243.472 0"/>
          <Point WireName="8:L1_h1" Position="444.813 228.11 0"/>
          <Point WireName="9:M1_m1" Position="201.282 207.018 0"/>
          <Point WireName="4:G3_g3" Position="572.506 372.024 0"/>
          <Point WireName="5:H3_l3" Position="330.692 352.102 0"/>
          <Point WireName="6:M3_m3" Position="191.433 341.035 0"/>
          <Point WireName="1:H5_h5" Position="494.971 503.496 0"/>
          <Point WireName="2:L5_i5" Position="378.799 491.479 0"/>
          <Point WireName="3:M5_m5" Position="180.594 470.546 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.813598"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.818667"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.729283"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-4.05304 2.60023"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-10.641 0.376959"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-12.3145 3.6795"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-2.27219 -2.5907"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-4.74188 1.62828"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-11.2286 3.95253"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-6.85288 1.39345"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-7.32395 1.04616"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-11.1332 -0.279551"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2590.25" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2590.249643"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="28" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="581.178 244.474 0"/>
          <Point WireName="8:L1_h1" Position="444.863 229.979 0"/>
          <Point WireName="9:M1_m1" Position="199.958 208.545 0"/>
          <Point WireName="4:G3_g3" Position="571.469 372.924 0"/>
          <Point WireName="5:H3_l3" Position="327.894 353.657 0"/>
          <Point WireName="6:M3_m3" Position="189.819 342.617 0"/>
          <Point WireName="1:H5_h5" Position="493.473 504.725 0"/>
          <Point WireName="2:L5_i5" Position="376.592 493.326 0"/>
          <Point WireName="3:M5_m5" Position="178.957 472.07 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.773167"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.65732"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.40711"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="0.30095 1.53175"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-7.48533 0.496525"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-8.8902 4.56021"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="1.97029 -3.70982"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.752735 2.24463"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-7.6495 4.94075"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-2.64187 0.892311"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-5.22223 1.46226"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-7.13238 0.701759"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2590.33" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2590.328000"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="29" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="580.828 246.885 0"/>
          <Point WireName="8:L1_h1" Position="444.809 231.299 0"/>
          <Point WireName="9:M1_m1" Position="201.306 208.329 0"/>
          <Point WireName="4:G3_g3" Position="571.003 375.425 0"/>
          <Point WireName="5:H3_l3" Position="329.414 354.316 0"/>
          <Point WireName="6:M3_m3" Position="190.163 342.688 0"/>
          <Point WireName="1:H5_h5" Position="493.173 506.851 0"/>
          <Point WireName="2:L5_i5" Position="376.714 494.064 0"/>
          <Point WireName="3:M5_m5" Position="178.949 472.137 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.817296"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.826709"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.388172"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-0.993272 1.31907"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-8.38894 -0.371248"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-8.57419 2.94354"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="0.94494 -3.7928"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.102681 1.08352"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-7.95438 3.65049"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-3.1319 0.677365"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-5.14453 0.254045"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-7.40518 -0.552234"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2590.41" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2590.405671"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="30" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="580.57 249.043 0"/>
          <Point WireName="8:L1_h1" Position="443.558 232.179 0"/>
          <Point WireName="9:M1_m1" Position="203.015 204.871 0"/>
          <Point WireName="4:G3_g3" Position="570.186 377.269 0"/>
          <Point WireName="5:H3_l3" Position="330.059 353.583 0"/>
          <Point WireName="6:M3_m3" Position="190.674 338.594 0"/>
          <Point WireName="1:H5_h5" Position="491.563 508.392 0"/>
          <Point WireName="2:L5_i5" Position="374.928 493.911 0"/>
          <Point WireName="3:M5_m5" Position="177.917 468.231 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.709458"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.609886"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.489254"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-1.50394 1.85077"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-7.63553 -0.309494"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.2466 -0.548602"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="0.367891 -3.51862"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.56741 -0.443799"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-7.33244 -0.421718"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-4.03004 0.971085"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-4.58554 -0.469052"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-7.83331 -4.3794"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2590.48" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2590.484057"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="31" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="581.547 247.697 0"/>
          <Point WireName="8:L1_h1" Position="442.679 230.59 0"/>
          <Point WireName="9:M1_m1" Position="203.593 204.52 0"/>
          <Point WireName="4:G3_g3" Position="570.165 375.696 0"/>
          <Point WireName="5:H3_l3" Position="331.112 353.177 0"/>
          <Point WireName="6:M3_m3" Position="190.715 337.261 0"/>
          <Point WireName="1:H5_h5" Position="489.937 507.016 0"/>
          <Point WireName="2:L5_i5" Position="372.155 492.85 0"/>
          <Point WireName="3:M5_m5" Position="177.782 466.58 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.887812"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.719344"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.547062"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-1.7032 3.38314"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-9.04669 2.18001"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-8.05391 5.14026"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="0.139658 -2.08547"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.62325 4.08766"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-7.70741 4.41308"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-4.92941 3.25476"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-6.54609 3.13582"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-7.41586 0.26368"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2590.56" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2590.561900"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="32" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="584.65 248.113 0"/>
          <Point WireName="8:L1_h1" Position="446.862 229.422 0"/>
          <Point WireName="9:M1_m1" Position="207.804 203.413 0"/>
          <Point WireName="4:G3_g3" Position="573.213 375.667 0"/>
          <Point WireName="5:H3_l3" Position="338.434 352.309 0"/>
          <Point WireName="6:M3_m3" Position="194.414 336.088 0"/>
          <Point WireName="1:H5_h5" Position="494.064 505.614 0"/>
          <Point WireName="2:L5_i5" Position="374.841 491.707 0"/>
          <Point WireName="3:M5_m5" Position="181.973 465.946 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.749365"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.14571"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.568508"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-3.17225 1.73441"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-8.97789 -0.495153"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-8.50305 3.3719"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-0.952411 -4.12332"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.911545 2.03391"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-8.23592 2.63518"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-4.52532 0.134339"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-7.30431 0.750547"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-7.0193 -0.919594"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2590.64" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2590.640186"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="33" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="587.091 248.808 0"/>
          <Point WireName="8:L1_h1" Position="448.227 228.632 0"/>
          <Point WireName="9:M1_m1" Position="211.621 198.766 0"/>
          <Point WireName="4:G3_g3" Position="575.002 376.182 0"/>
          <Point WireName="5:H3_l3" Position="342.658 350.969 0"/>
          <Point WireName="6:M3_m3" Position="197.122 333.122 0"/>
          <Point WireName="1:H5_h5" Position="494.932 505.735 0"/>
          <Point WireName="2:L5_i5" Position="374.274 490.003 0"/>
          <Point WireName="3:M5_m5" Position="183.315 462.634 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.631426"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.06214"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.482848"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-0.031696 -0.657886"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-5.09703 -3.15339"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-4.17084 -1.63124"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="2.37346 -6.58424"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="4.57297 -0.803133"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-4.17503 -0.575145"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-1.31323 -2.15262"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-4.29811 -2.33487"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-3.48827 -4.36234"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2590.72" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2590.717857"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="34" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="589.356 248.252 0"/>
          <Point WireName="8:L1_h1" Position="447.043 228.434 0"/>
          <Point WireName="9:M1_m1" Position="214.258 198.324 0"/>
          <Point WireName="4:G3_g3" Position="576.346 375.836 0"/>
          <Point WireName="5:H3_l3" Position="345.27 350.639 0"/>
          <Point WireName="6:M3_m3" Position="199.994 331.985 0"/>
          <Point WireName="1:H5_h5" Position="495.088 505.665 0"/>
          <Point WireName="2:L5_i5" Position="371.589 489.223 0"/>
          <Point WireName="3:M5_m5" Position="186.3 460.866 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.884342"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.894542"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="1.06199"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-5.62574 5.8963"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-10.7795 4.47852"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-9.38097 5.78308"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-3.92462 0.21345"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-3.74001 6.03951"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-8.93332 6.17677"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-8.57998 5.07767"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-12.0566 4.73646"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-7.91585 1.79113"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2590.8" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2590.795886"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="35" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="593.821 247.346 0"/>
          <Point WireName="8:L1_h1" Position="448.965 226.657 0"/>
          <Point WireName="9:M1_m1" Position="217.104 199.299 0"/>
          <Point WireName="4:G3_g3" Position="580.616 374.63 0"/>
          <Point WireName="5:H3_l3" Position="350.373 349.627 0"/>
          <Point WireName="6:M3_m3" Position="204.299 332.111 0"/>
          <Point WireName="1:H5_h5" Position="499.772 504.239 0"/>
          <Point WireName="2:L5_i5" Position="374.146 488.008 0"/>
          <Point WireName="3:M5_m5" Position="190.012 460.918 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.702425"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.513722"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.921327"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-3.16398 1.69892"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-8.76855 0.19902"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-8.60769 4.81361"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-1.25936 -4.2275"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-2.31864 2.35126"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-6.30223 4.41551"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-5.11372 0.699297"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-9.34504 1.19659"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-5.4787 0.0124142"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2590.87" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2590.873914"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="36" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="598.085 247.463 0"/>
          <Point WireName="8:L1_h1" Position="452.338 225.3 0"/>
          <Point WireName="9:M1_m1" Position="222.897 198.077 0"/>
          <Point WireName="4:G3_g3" Position="585.087 374.24 0"/>
          <Point WireName="5:H3_l3" Position="356.177 347.734 0"/>
          <Point WireName="6:M3_m3" Position="209.582 330.746 0"/>
          <Point WireName="1:H5_h5" Position="504.871 503.466 0"/>
          <Point WireName="2:L5_i5" Position="378.448 485.991 0"/>
          <Point WireName="3:M5_m5" Position="193.783 459.396 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.879637"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.511865"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.932583"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-3.76523 1.78321"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-9.98924 -1.3964"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.5096 2.93669"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-1.83744 -4.67607"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.92713 -0.0485051"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-5.89889 2.36931"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-5.21927 -0.263442"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-9.85138 -1.16685"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-6.77088 -2.21683"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2590.95" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2590.952300"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="37" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="601.762 246.37 0"/>
          <Point WireName="8:L1_h1" Position="456.847 224.274 0"/>
          <Point WireName="9:M1_m1" Position="229.934 197.131 0"/>
          <Point WireName="4:G3_g3" Position="589.149 373.338 0"/>
          <Point WireName="5:H3_l3" Position="361.832 346.423 0"/>
          <Point WireName="6:M3_m3" Position="216.943 329.472 0"/>
          <Point WireName="1:H5_h5" Position="509.107 502.569 0"/>
          <Point WireName="2:L5_i5" Position="384.042 484.761 0"/>
          <Point WireName="3:M5_m5" Position="201.977 458.214 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.599414"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.122598"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.58525"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-3.10839 3.36807"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-6.43139 0.292087"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-3.41417 4.03585"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-0.97822 -2.92723"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.46559 0.628826"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-1.66169 3.11419"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-4.35558 1.35911"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-5.91959 0.141078"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-1.88471 -1.40694"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2591.03" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2591.030100"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="38" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="608.473 243.646 0"/>
          <Point WireName="8:L1_h1" Position="462.453 224.025 0"/>
          <Point WireName="9:M1_m1" Position="231.486 196.517 0"/>
          <Point WireName="4:G3_g3" Position="596.675 370.816 0"/>
          <Point WireName="5:H3_l3" Position="364.995 347.009 0"/>
          <Point WireName="6:M3_m3" Position="220.124 329.545 0"/>
          <Point WireName="1:H5_h5" Position="515.853 501.338 0"/>
          <Point WireName="2:L5_i5" Position="387.388 485.219 0"/>
          <Point WireName="3:M5_m5" Position="204.636 457.273 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.832857"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.537301"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="1.25671"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-4.85658 4.18513"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-10.6703 2.77553"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-10.142 5.33672"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-2.41714 -1.97457"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-5.76299 3.87696"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-7.26678 5.03592"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-7.0516 3.26541"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-13.0878 3.0486"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-8.51707 -0.565577"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2591.11" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2591.107971"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="39" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="611.677 242.437 0"/>
          <Point WireName="8:L1_h1" Position="463.621 221.204 0"/>
          <Point WireName="9:M1_m1" Position="231.29 194.656 0"/>
          <Point WireName="4:G3_g3" Position="600.143 369.224 0"/>
          <Point WireName="5:H3_l3" Position="367.772 344.824 0"/>
          <Point WireName="6:M3_m3" Position="219.843 328.762 0"/>
          <Point WireName="1:H5_h5" Position="519.214 498.95 0"/>
          <Point WireName="2:L5_i5" Position="388.333 482.362 0"/>
          <Point WireName="3:M5_m5" Position="204.712 457.506 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.413076"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.468374"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.863575"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-1.15165 2.8876"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-5.83732 0.27709"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-9.81185 3.38965"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="1.57812 -3.65578"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-5.66137 1.18529"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-6.99472 4.16467"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-3.1326 0.786204"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-8.89037 0.449979"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-7.86212 -0.422322"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2591.19" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2591.185900"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="40" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="610.841 241.518 0"/>
          <Point WireName="8:L1_h1" Position="461.408 220.341 0"/>
          <Point WireName="9:M1_m1" Position="232.785 194.185 0"/>
          <Point WireName="4:G3_g3" Position="598.799 369.099 0"/>
          <Point WireName="5:H3_l3" Position="371.613 343.739 0"/>
          <Point WireName="6:M3_m3" Position="221.756 327.84 0"/>
          <Point WireName="1:H5_h5" Position="518.523 498.365 0"/>
          <Point WireName="2:L5_i5" Position="388.053 481.026 0"/>
          <Point WireName="3:M5_m5" Position="206.725 456.137 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.434352"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.191354"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.67459"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-0.669723 3.10418"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-5.22749 1.04353"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.01652 4.81856"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="1.80891 -2.6154"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.92886 1.50883"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-3.52539 5.17257"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-1.99378 1.52339"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-5.94572 0.879198"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-4.03445 0.168801"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2591.26" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2591.264457"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="41" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="612.506 240.34 0"/>
          <Point WireName="8:L1_h1" Position="460.649 218.742 0"/>
          <Point WireName="9:M1_m1" Position="234.563 190.381 0"/>
          <Point WireName="4:G3_g3" Position="600.51 367.617 0"/>
          <Point WireName="5:H3_l3" Position="375.334 342.785 0"/>
          <Point WireName="6:M3_m3" Position="222.182 325.806 0"/>
          <Point WireName="1:H5_h5" Position="519.939 496.951 0"/>
          <Point WireName="2:L5_i5" Position="386.107 479.256 0"/>
          <Point WireName="3:M5_m5" Position="206.666 454.237 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.225771"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.241266"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.621733"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="0.347162 1.56318"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.04023 -0.513022"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.86452 0.481376"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="2.84157 -4.4707"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-2.40457 -0.384855"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-3.75595 2.59585"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-1.28416 -0.301272"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-5.66398 -0.975231"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-4.78188 -2.28471"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2591.34" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2591.342200"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="42" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="613.274 239.149 0"/>
          <Point WireName="8:L1_h1" Position="459.854 215.416 0"/>
          <Point WireName="9:M1_m1" Position="236.88 189.506 0"/>
          <Point WireName="4:G3_g3" Position="600.769 366.1 0"/>
          <Point WireName="5:H3_l3" Position="379.883 341.499 0"/>
          <Point WireName="6:M3_m3" Position="224.727 324.954 0"/>
          <Point WireName="1:H5_h5" Position="520.652 494.579 0"/>
          <Point WireName="2:L5_i5" Position="383.784 476.786 0"/>
          <Point WireName="3:M5_m5" Position="208.442 453.273 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.328149"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.103375"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="1.03054"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-0.753115 1.64735"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.81574 -1.98128"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.42316 1.70972"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="1.49255 -4.67828"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.35666 -0.124124"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-2.82621 3.88116"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-1.92083 -1.19198"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-7.87264 -1.47888"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-4.36154 -1.07667"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2591.42" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2591.420700"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="43" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="614.948 239.469 0"/>
          <Point WireName="8:L1_h1" Position="456.956 215.838 0"/>
          <Point WireName="9:M1_m1" Position="241.454 190.134 0"/>
          <Point WireName="4:G3_g3" Position="602.519 366.756 0"/>
          <Point WireName="5:H3_l3" Position="389.153 343.313 0"/>
          <Point WireName="6:M3_m3" Position="229.461 324.881 0"/>
          <Point WireName="1:H5_h5" Position="522.899 496 0"/>
          <Point WireName="2:L5_i5" Position="385.869 477.274 0"/>
          <Point WireName="3:M5_m5" Position="214.034 454.126 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.567237"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.318007"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.745051"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-1.38161 2.53294"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-5.2883 -0.676758"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-3.00238 2.48261"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="0.832928 -3.47637"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.9203 1.50294"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-0.351842 3.93401"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-2.16423 0.686277"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-5.23378 -0.286058"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-1.13503 -0.117351"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2591.5" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2591.498757"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="44" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="618.188 238.807 0"/>
          <Point WireName="8:L1_h1" Position="453.745 217.346 0"/>
          <Point WireName="9:M1_m1" Position="241.272 191.905 0"/>
          <Point WireName="4:G3_g3" Position="606.135 366.803 0"/>
          <Point WireName="5:H3_l3" Position="394.175 345.226 0"/>
          <Point WireName="6:M3_m3" Position="229.59 325.845 0"/>
          <Point WireName="1:H5_h5" Position="525.067 496.648 0"/>
          <Point WireName="2:L5_i5" Position="382.11 478.311 0"/>
          <Point WireName="3:M5_m5" Position="213.554 454.886 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.461768"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.113988"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.760598"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-0.797974 0.216235"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-5.51078 -0.296109"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.65845 2.10906"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="1.6938 -5.11042"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.29829 0.718631"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-2.79591 2.72606"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-2.8198 -0.456425"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-7.07507 -0.60277"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-4.28697 -1.55652"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2591.58" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2591.577257"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="45" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="619.181 239.685 0"/>
          <Point WireName="8:L1_h1" Position="450.968 216.984 0"/>
          <Point WireName="9:M1_m1" Position="241.193 192.265 0"/>
          <Point WireName="4:G3_g3" Position="607.008 367.276 0"/>
          <Point WireName="5:H3_l3" Position="397.965 346.465 0"/>
          <Point WireName="6:M3_m3" Position="230.073 327.117 0"/>
          <Point WireName="1:H5_h5" Position="525.171 496.999 0"/>
          <Point WireName="2:L5_i5" Position="379.017 478.527 0"/>
          <Point WireName="3:M5_m5" Position="213.416 455.762 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.434379"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.0970685"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.827842"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="0.405138 -0.47025"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-4.67672 -1.29727"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.53318 1.99758"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="3.12595 -6.15684"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.213821 0.61455"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-1.7595 3.57218"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-1.80954 -1.39715"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-6.63162 -0.917822"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-3.52387 -1.06045"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2591.66" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2591.655071"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="46" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="620.873 241.817 0"/>
          <Point WireName="8:L1_h1" Position="447.578 216.947 0"/>
          <Point WireName="9:M1_m1" Position="242.076 190.635 0"/>
          <Point WireName="4:G3_g3" Position="607.453 368.642 0"/>
          <Point WireName="5:H3_l3" Position="403.657 345.777 0"/>
          <Point WireName="6:M3_m3" Position="230.76 326.284 0"/>
          <Point WireName="1:H5_h5" Position="526.751 497.86 0"/>
          <Point WireName="2:L5_i5" Position="377.569 477.129 0"/>
          <Point WireName="3:M5_m5" Position="214.738 455.073 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.434426"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.0403314"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.711175"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="0.565237 2.55221"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-4.91659 0.340774"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-6.07887 1.61972"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="2.16495 -3.88498"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.267113 0.43906"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-2.37495 4.00598"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-1.49159 0.445068"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-5.72628 -0.71495"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-3.37718 -0.467425"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2591.73" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2591.733786"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="47" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="620.646 240.326 0"/>
          <Point WireName="8:L1_h1" Position="443.899 214.904 0"/>
          <Point WireName="9:M1_m1" Position="243.355 188.333 0"/>
          <Point WireName="4:G3_g3" Position="608.071 368.742 0"/>
          <Point WireName="5:H3_l3" Position="407.76 344.815 0"/>
          <Point WireName="6:M3_m3" Position="231.159 324.542 0"/>
          <Point WireName="1:H5_h5" Position="527.147 497.098 0"/>
          <Point WireName="2:L5_i5" Position="374.476 475.341 0"/>
          <Point WireName="3:M5_m5" Position="214.085 453.348 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.492604"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.193882"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.690906"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-0.329013 -0.774653"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-5.34721 -2.73941"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.43644 -1.92767"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="2.34676 -5.60357"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.441094 -2.54974"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-2.38045 1.03622"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-1.2952 -2.01946"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-5.68901 -3.52257"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-4.20387 -3.40343"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2591.81" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2591.811757"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="48" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="621.794 239.758 0"/>
          <Point WireName="8:L1_h1" Position="440.92 214.31 0"/>
          <Point WireName="9:M1_m1" Position="244.325 188.637 0"/>
          <Point WireName="4:G3_g3" Position="608.31 367.942 0"/>
          <Point WireName="5:H3_l3" Position="412.983 345.416 0"/>
          <Point WireName="6:M3_m3" Position="232.823 324.321 0"/>
          <Point WireName="1:H5_h5" Position="526.771 495.931 0"/>
          <Point WireName="2:L5_i5" Position="371.511 474.506 0"/>
          <Point WireName="3:M5_m5" Position="216.109 453.766 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.418414"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.223644"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.804832"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="2.30527 -0.296094"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-2.7771 -1.44704"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-3.01502 0.0200085"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="4.25183 -5.32928"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.71983 -1.07004"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="0.913391 2.48574"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.166953 -1.98536"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-3.85052 -2.50574"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-0.37046 -1.28619"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2591.89" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2591.890357"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="49" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="623.736 239.166 0"/>
          <Point WireName="8:L1_h1" Position="439.171 214.379 0"/>
          <Point WireName="9:M1_m1" Position="245.648 188.756 0"/>
          <Point WireName="4:G3_g3" Position="611.105 368.093 0"/>
          <Point WireName="5:H3_l3" Position="418.292 347.038 0"/>
          <Point WireName="6:M3_m3" Position="234.708 324.491 0"/>
          <Point WireName="1:H5_h5" Position="530.147 495.418 0"/>
          <Point WireName="2:L5_i5" Position="369.257 474.551 0"/>
          <Point WireName="3:M5_m5" Position="218.01 453.727 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.596041"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.247297"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="1.43641"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="0.662771 -0.808792"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-5.95921 -1.21895"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.19727 -0.227035"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="3.33184 -5.11948"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.3885 0.109851"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-0.838178 2.27055"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-0.289119 -2.53353"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-8.28484 -2.4554"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-2.236 -1.73134"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2591.97" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2591.968143"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="50" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="625.767 238.772 0"/>
          <Point WireName="8:L1_h1" Position="437.846 212.914 0"/>
          <Point WireName="9:M1_m1" Position="247.71 188.831 0"/>
          <Point WireName="4:G3_g3" Position="613.512 367.71 0"/>
          <Point WireName="5:H3_l3" Position="421.435 346.742 0"/>
          <Point WireName="6:M3_m3" Position="236.277 323.092 0"/>
          <Point WireName="1:H5_h5" Position="531.181 494.896 0"/>
          <Point WireName="2:L5_i5" Position="367.791 472.777 0"/>
          <Point WireName="3:M5_m5" Position="218.973 452.323 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.42089"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.341803"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="1.22357"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="1.96924 0.862567"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.49893 -0.0392948"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-3.78423 1.84591"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="5.01796 -3.4435"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.647102 1.26267"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="0.0863786 2.8623"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.0422012 -1.01399"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-6.90638 -1.73438"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-1.91342 -1.15019"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2592.05" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2592.046286"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="51" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="628.437 238.469 0"/>
          <Point WireName="8:L1_h1" Position="437.482 212.336 0"/>
          <Point WireName="9:M1_m1" Position="251.559 188.867 0"/>
          <Point WireName="4:G3_g3" Position="615.706 366.911 0"/>
          <Point WireName="5:H3_l3" Position="428.118 346.041 0"/>
          <Point WireName="6:M3_m3" Position="240.358 324.203 0"/>
          <Point WireName="1:H5_h5" Position="533.271 495.394 0"/>
          <Point WireName="2:L5_i5" Position="368.06 472.976 0"/>
          <Point WireName="3:M5_m5" Position="222.548 452.272 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.224998"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.613128"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.965432"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="3.39316 0.999573"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="0.0439697 1.03498"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-1.21194 3.32384"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="6.28078 -3.75844"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.67001 0.894304"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="3.20526 5.45954"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="1.50952 0.179637"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-3.41013 0.120008"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="1.01277 0.329527"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2592.13" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2592.125257"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="52" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="632.719 238.895 0"/>
          <Point WireName="8:L1_h1" Position="438.408 211.947 0"/>
          <Point WireName="9:M1_m1" Position="255.327 189.968 0"/>
          <Point WireName="4:G3_g3" Position="619.679 367.084 0"/>
          <Point WireName="5:H3_l3" Position="434.779 346.896 0"/>
          <Point WireName="6:M3_m3" Position="243.411 323.841 0"/>
          <Point WireName="1:H5_h5" Position="537.376 495.147 0"/>
          <Point WireName="2:L5_i5" Position="369.263 472.671 0"/>
          <Point WireName="3:M5_m5" Position="226.12 452.7 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.393976"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.387598"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="1.18538"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="3.18909 -0.96969"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.52496 -1.64576"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-1.76796 1.7101"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="5.68909 -5.9953"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.06573 -1.06496"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="1.85522 2.3684"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.99794 -2.54643"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-5.20138 -2.58658"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="0.104152 -1.98807"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2592.2" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2592.203571"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="53" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="635.302 240.112 0"/>
          <Point WireName="8:L1_h1" Position="437.207 210.687 0"/>
          <Point WireName="9:M1_m1" Position="256.566 188.063 0"/>
          <Point WireName="4:G3_g3" Position="620.848 367.303 0"/>
          <Point WireName="5:H3_l3" Position="439.597 346.142 0"/>
          <Point WireName="6:M3_m3" Position="244.45 323.504 0"/>
          <Point WireName="1:H5_h5" Position="539.643 495.786 0"/>
          <Point WireName="2:L5_i5" Position="368.845 471.901 0"/>
          <Point WireName="3:M5_m5" Position="227.296 452.033 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.135639"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.508914"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.839312"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="4.1881 1.44861"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="0.795226 -0.803009"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-2.06705 1.38409"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="5.39568 -4.55757"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.850422 -1.0571"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="1.47774 3.62793"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="1.93285 -0.608915"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-3.1329 -1.36306"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-0.0147241 -1.04109"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2592.28" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2592.281286"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="54" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="637.798 239.92 0"/>
          <Point WireName="8:L1_h1" Position="435.959 211.204 0"/>
          <Point WireName="9:M1_m1" Position="258.377 188.449 0"/>
          <Point WireName="4:G3_g3" Position="623.064 367.63 0"/>
          <Point WireName="5:H3_l3" Position="443.595 347.036 0"/>
          <Point WireName="6:M3_m3" Position="246.609 323.539 0"/>
          <Point WireName="1:H5_h5" Position="541.605 496.417 0"/>
          <Point WireName="2:L5_i5" Position="369.215 472.344 0"/>
          <Point WireName="3:M5_m5" Position="230.273 451.481 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.446536"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.385009"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="1.12525"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="4.29985 -0.632389"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.9095 -1.78012"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-2.53814 0.400221"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="5.39564 -6.09487"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.93512 -1.88624"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="1.52375 2.31699"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="1.86339 -1.73081"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-4.05297 -2.34432"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="1.01765 -2.91341"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2592.36" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2592.359714"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="55" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="639.693 238.692 0"/>
          <Point WireName="8:L1_h1" Position="434.256 210.982 0"/>
          <Point WireName="9:M1_m1" Position="259.54 188.904 0"/>
          <Point WireName="4:G3_g3" Position="625.529 368.103 0"/>
          <Point WireName="5:H3_l3" Position="448.766 347.969 0"/>
          <Point WireName="6:M3_m3" Position="248.007 322.64 0"/>
          <Point WireName="1:H5_h5" Position="541.975 495.454 0"/>
          <Point WireName="2:L5_i5" Position="368.155 472.244 0"/>
          <Point WireName="3:M5_m5" Position="231.259 450.574 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.3474"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.378425"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.890148"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="4.35083 1.08115"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.79495 1.0778"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-3.22279 3.09055"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="5.78901 -2.7117"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.72582 1.16339"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="0.847541 3.62268"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-0.0652723 0.0680742"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-4.7707 0.369221"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-0.29857 -1.64756"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2592.44" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2592.437600"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="56" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="641.048 238.996 0"/>
          <Point WireName="8:L1_h1" Position="432.367 209.382 0"/>
          <Point WireName="9:M1_m1" Position="260.391 186.733 0"/>
          <Point WireName="4:G3_g3" Position="626.521 368.027 0"/>
          <Point WireName="5:H3_l3" Position="451.37 347.67 0"/>
          <Point WireName="6:M3_m3" Position="248.391 321.864 0"/>
          <Point WireName="1:H5_h5" Position="544.162 494.918 0"/>
          <Point WireName="2:L5_i5" Position="367.216 470.762 0"/>
          <Point WireName="3:M5_m5" Position="232.158 449.59 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.31125"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.559622"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.82638"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="4.47542 -1.55705"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.50364 -2.52796"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-3.62196 -1.174"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="5.86242 -5.70107"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.136686 -2.11674"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="0.292747 0.782328"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="1.51167 -3.21072"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-3.43233 -3.06087"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-0.0255906 -4.66656"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2592.52" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2592.516114"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="57" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="642.634 238.221 0"/>
          <Point WireName="8:L1_h1" Position="428.699 205.868 0"/>
          <Point WireName="9:M1_m1" Position="260.9 183.881 0"/>
          <Point WireName="4:G3_g3" Position="627.973 366.306 0"/>
          <Point WireName="5:H3_l3" Position="455.07 344.404 0"/>
          <Point WireName="6:M3_m3" Position="247.025 316.938 0"/>
          <Point WireName="1:H5_h5" Position="544.028 493.313 0"/>
          <Point WireName="2:L5_i5" Position="364.341 466.929 0"/>
          <Point WireName="3:M5_m5" Position="228.494 444.966 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.795242"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.631556"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.749606"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="9.10377 -1.00328"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="0.0235724 -3.71838"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-0.0836523 -1.4444"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.7341 -6.03178"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="5.43706 -3.6848"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="2.332 -1.50113"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.17002 -3.15534"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-1.00657 -4.43636"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="0.0909025 -6.587"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2592.59" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2592.593814"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="58" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="640.833 236.005 0"/>
          <Point WireName="8:L1_h1" Position="425.397 202.909 0"/>
          <Point WireName="9:M1_m1" Position="261.109 180.997 0"/>
          <Point WireName="4:G3_g3" Position="625.748 363.388 0"/>
          <Point WireName="5:H3_l3" Position="456.537 342.391 0"/>
          <Point WireName="6:M3_m3" Position="247.374 315.24 0"/>
          <Point WireName="1:H5_h5" Position="541.923 491.014 0"/>
          <Point WireName="2:L5_i5" Position="361.477 463.817 0"/>
          <Point WireName="3:M5_m5" Position="228.529 443.549 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.592814"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.454003"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.627471"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="5.52977 0.0261774"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.84371 -2.07173"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-1.60649 0.526894"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="7.23205 -5.62521"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.94854 -2.0514"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="1.4453 1.73505"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="2.29083 -1.78302"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-2.27966 -2.77827"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-0.612967 -2.99192"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2592.67" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2592.671571"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="59" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="641.762 235.777 0"/>
          <Point WireName="8:L1_h1" Position="424.283 204.258 0"/>
          <Point WireName="9:M1_m1" Position="262.007 182.545 0"/>
          <Point WireName="4:G3_g3" Position="626.274 363.454 0"/>
          <Point WireName="5:H3_l3" Position="459.403 343.802 0"/>
          <Point WireName="6:M3_m3" Position="248.887 318.395 0"/>
          <Point WireName="1:H5_h5" Position="542.44 491.369 0"/>
          <Point WireName="2:L5_i5" Position="360.913 465.571 0"/>
          <Point WireName="3:M5_m5" Position="230.453 445.397 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.306221"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.56885"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.393646"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="4.65686 1.25534"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.12771 0.925697"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-2.45061 2.92627"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="5.78035 -4.13254"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.593214 0.0358844"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="1.04018 5.71032"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.665741 -0.133447"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-2.22457 0.388141"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-0.782763 -0.353414"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2592.75" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2592.749857"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="60" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="643.967 237.313 0"/>
          <Point WireName="8:L1_h1" Position="424.272 204.632 0"/>
          <Point WireName="9:M1_m1" Position="261.533 182.779 0"/>
          <Point WireName="4:G3_g3" Position="628.344 364.803 0"/>
          <Point WireName="5:H3_l3" Position="461.222 344.668 0"/>
          <Point WireName="6:M3_m3" Position="248.384 319.608 0"/>
          <Point WireName="1:H5_h5" Position="544.282 492.362 0"/>
          <Point WireName="2:L5_i5" Position="359.811 465.668 0"/>
          <Point WireName="3:M5_m5" Position="229.923 445.896 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.28272"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.697837"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.549556"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="7.52078 -0.323555"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="0.804923 -1.35148"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-2.30167 0.520001"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="8.66254 -5.87774"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.02891 -2.16115"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="1.31464 4.30427"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="3.46847 -2.13367"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-1.36653 -2.13048"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-0.380641 -2.45187"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2592.83" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2592.828186"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="61" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="643.434 237.523 0"/>
          <Point WireName="8:L1_h1" Position="422.487 204.546 0"/>
          <Point WireName="9:M1_m1" Position="262.743 185.487 0"/>
          <Point WireName="4:G3_g3" Position="627.769 365.278 0"/>
          <Point WireName="5:H3_l3" Position="464.27 345.209 0"/>
          <Point WireName="6:M3_m3" Position="249.673 320.867 0"/>
          <Point WireName="1:H5_h5" Position="545.409 492.831 0"/>
          <Point WireName="2:L5_i5" Position="359.383 466.459 0"/>
          <Point WireName="3:M5_m5" Position="231.97 447.462 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.557037"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.656968"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.884647"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="8.76732 0.313631"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="1.87974 -0.73425"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="0.641228 3.84939"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="9.93683 -4.96896"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="5.86026 -1.25823"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="4.4058 6.19292"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="6.50545 -1.19079"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="0.975927 -0.639287"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="3.53692 -0.249049"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2592.91" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2592.905829"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="62" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="644.151 238.953 0"/>
          <Point WireName="8:L1_h1" Position="419.294 207.78 0"/>
          <Point WireName="9:M1_m1" Position="262.738 188.579 0"/>
          <Point WireName="4:G3_g3" Position="628.598 367.978 0"/>
          <Point WireName="5:H3_l3" Position="466.08 348.906 0"/>
          <Point WireName="6:M3_m3" Position="250.577 322.719 0"/>
          <Point WireName="1:H5_h5" Position="544.058 495.594 0"/>
          <Point WireName="2:L5_i5" Position="357.486 469.274 0"/>
          <Point WireName="3:M5_m5" Position="232.335 449.873 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.531191"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.875571"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.626992"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="9.19622 0.980251"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="1.90254 1.82214"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="0.362799 5.43277"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.2591 -3.07063"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="3.93075 0.841691"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="4.81819 6.49706"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="4.43187 0.608044"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="1.03158 1.2426"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="3.19223 0.575507"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2592.98" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2592.984743"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="63" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="644.32 240.469 0"/>
          <Point WireName="8:L1_h1" Position="416.148 209.579 0"/>
          <Point WireName="9:M1_m1" Position="261.606 189.633 0"/>
          <Point WireName="4:G3_g3" Position="629.108 369.709 0"/>
          <Point WireName="5:H3_l3" Position="467.802 351.486 0"/>
          <Point WireName="6:M3_m3" Position="249.41 325.573 0"/>
          <Point WireName="1:H5_h5" Position="542.803 497.618 0"/>
          <Point WireName="2:L5_i5" Position="355.066 471.01 0"/>
          <Point WireName="3:M5_m5" Position="232.94 451.585 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.580907"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.629281"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.839111"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="7.13955 -2.75557"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-2.39968 -1.53694"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-2.86556 1.14509"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="8.53166 -6.59575"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.63033 -1.99585"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="1.54173 4.00575"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.947055 -2.64447"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-2.73895 -2.222"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="1.67494 -3.06263"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2593.06" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2593.062700"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="64" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="643.813 241.919 0"/>
          <Point WireName="8:L1_h1" Position="415.752 210.558 0"/>
          <Point WireName="9:M1_m1" Position="261.004 190.728 0"/>
          <Point WireName="4:G3_g3" Position="629.823 370.673 0"/>
          <Point WireName="5:H3_l3" Position="469.838 353.056 0"/>
          <Point WireName="6:M3_m3" Position="248.387 327.152 0"/>
          <Point WireName="1:H5_h5" Position="544.317 498.65 0"/>
          <Point WireName="2:L5_i5" Position="354.276 472.069 0"/>
          <Point WireName="3:M5_m5" Position="231.688 452.96 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.166359"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.844294"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.408059"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="7.91835 -0.340543"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="2.14615 0.501056"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-2.14243 2.46741"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.3262 -4.70569"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.38122 -0.296972"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="1.63914 5.77193"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="3.34338 -0.848444"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="0.214458 -0.351971"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="1.3382 -1.53986"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2593.14" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2593.141271"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="65" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="641.268 242.333 0"/>
          <Point WireName="8:L1_h1" Position="413.972 209.112 0"/>
          <Point WireName="9:M1_m1" Position="260.307 189.869 0"/>
          <Point WireName="4:G3_g3" Position="627.332 371.253 0"/>
          <Point WireName="5:H3_l3" Position="470.406 353.531 0"/>
          <Point WireName="6:M3_m3" Position="247.854 326.465 0"/>
          <Point WireName="1:H5_h5" Position="543.404 498.326 0"/>
          <Point WireName="2:L5_i5" Position="352.898 471.01 0"/>
          <Point WireName="3:M5_m5" Position="231.389 452.199 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.394905"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.647615"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.623076"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="5.99929 -4.07148"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="1.41982 -5.08652"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-2.2259 -2.63544"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="8.4655 -8.28367"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="3.01854 -4.10096"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="1.72347 0.828542"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="3.0616 -5.35978"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="0.0194246 -5.56718"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="1.66041 -6.57015"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2593.22" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2593.218829"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="66" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="640.464 241.336 0"/>
          <Point WireName="8:L1_h1" Position="411.665 208.44 0"/>
          <Point WireName="9:M1_m1" Position="258.538 189.045 0"/>
          <Point WireName="4:G3_g3" Position="626.539 370.367 0"/>
          <Point WireName="5:H3_l3" Position="468.642 352.794 0"/>
          <Point WireName="6:M3_m3" Position="246.302 325.728 0"/>
          <Point WireName="1:H5_h5" Position="542.791 497.435 0"/>
          <Point WireName="2:L5_i5" Position="350.194 470.385 0"/>
          <Point WireName="3:M5_m5" Position="230.148 451.298 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.0984415"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.726247"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.745416"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="6.3454 1.18927"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="0.705402 0.0567976"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-2.90836 1.94377"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="8.52947 -2.94882"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.59484 0.965949"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="0.963944 5.45783"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="3.00154 -0.209243"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-1.97644 -0.553128"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="0.919131 -2.14043"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2593.3" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2593.296843"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="67" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="639.945 239.924 0"/>
          <Point WireName="8:L1_h1" Position="411.312 207.884 0"/>
          <Point WireName="9:M1_m1" Position="258.236 188.568 0"/>
          <Point WireName="4:G3_g3" Position="626.18 368.914 0"/>
          <Point WireName="5:H3_l3" Position="468.614 351.963 0"/>
          <Point WireName="6:M3_m3" Position="246.245 324.972 0"/>
          <Point WireName="1:H5_h5" Position="542.956 496.273 0"/>
          <Point WireName="2:L5_i5" Position="350.34 469.756 0"/>
          <Point WireName="3:M5_m5" Position="230.056 450.536 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.336226"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.667996"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.960775"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="7.95134 -0.501593"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="1.10175 -0.857245"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-1.20845 1.3647"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.3495 -4.67452"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="4.74665 0.0830237"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="2.96331 4.60462"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.37969 -1.60943"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-0.614834 -1.46582"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="2.93662 -2.99563"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2593.37" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2593.374486"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="68" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="639.565 238.516 0"/>
          <Point WireName="8:L1_h1" Position="408.098 205.32 0"/>
          <Point WireName="9:M1_m1" Position="258.228 186.578 0"/>
          <Point WireName="4:G3_g3" Position="625.767 367.485 0"/>
          <Point WireName="5:H3_l3" Position="469.077 350.736 0"/>
          <Point WireName="6:M3_m3" Position="246.138 323.08 0"/>
          <Point WireName="1:H5_h5" Position="541.885 495.062 0"/>
          <Point WireName="2:L5_i5" Position="349.596 467.681 0"/>
          <Point WireName="3:M5_m5" Position="229.565 448.755 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.610684"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.739479"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.792854"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="7.86166 -2.60622"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-0.263314 -4.32414"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-0.943211 -2.03922"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.0015 -6.83574"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="3.74976 -2.38123"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="2.90478 1.2649"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="4.14539 -3.70608"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-0.369842 -4.6215"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="2.26957 -6.25841"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2593.45" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2593.452771"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="69" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="638.916 236.962 0"/>
          <Point WireName="8:L1_h1" Position="406.726 203.32 0"/>
          <Point WireName="9:M1_m1" Position="257.71 184.275 0"/>
          <Point WireName="4:G3_g3" Position="625.178 365.948 0"/>
          <Point WireName="5:H3_l3" Position="468.473 349.137 0"/>
          <Point WireName="6:M3_m3" Position="244.729 320.783 0"/>
          <Point WireName="1:H5_h5" Position="540.876 493.37 0"/>
          <Point WireName="2:L5_i5" Position="347.701 465.683 0"/>
          <Point WireName="3:M5_m5" Position="228.161 446.893 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.512609"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.797945"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.692396"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="7.54475 -1.44872"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-0.24143 -3.09034"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-1.2451 -1.02775"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="9.93671 -5.63675"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.50798 -1.16095"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="1.9039 2.30493"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="3.83461 -2.53914"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-0.716894 -3.32736"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="1.46627 -4.7598"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2593.53" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2593.530371"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="70" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="637.727 235.307 0"/>
          <Point WireName="8:L1_h1" Position="409.048 203.443 0"/>
          <Point WireName="9:M1_m1" Position="259 185.411 0"/>
          <Point WireName="4:G3_g3" Position="624.441 364.309 0"/>
          <Point WireName="5:H3_l3" Position="469.019 348.818 0"/>
          <Point WireName="6:M3_m3" Position="246.1 321.976 0"/>
          <Point WireName="1:H5_h5" Position="540.126 492.853 0"/>
          <Point WireName="2:L5_i5" Position="349.662 466.233 0"/>
          <Point WireName="3:M5_m5" Position="229.191 448.419 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.18822"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.834265"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.218002"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="5.77133 -0.526586"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="2.45259 -0.756623"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-0.470555 1.86418"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="8.35662 -4.73537"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.40508 0.615007"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="2.50111 5.21866"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="1.99434 -0.68773"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="0.829991 -0.734757"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="1.46399 -1.54954"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2593.61" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2593.608871"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="71" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="639.164 236.421 0"/>
          <Point WireName="8:L1_h1" Position="405.904 205.407 0"/>
          <Point WireName="9:M1_m1" Position="259.2 187.85 0"/>
          <Point WireName="4:G3_g3" Position="625.618 365.607 0"/>
          <Point WireName="5:H3_l3" Position="472.075 350.293 0"/>
          <Point WireName="6:M3_m3" Position="246.843 322.872 0"/>
          <Point WireName="1:H5_h5" Position="540.86 494.738 0"/>
          <Point WireName="2:L5_i5" Position="349.063 467.586 0"/>
          <Point WireName="3:M5_m5" Position="229.859 450.117 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.661821"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.662509"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.528739"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="6.35187 2.8815"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.83841 3.29627"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-1.1608 6.31896"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="8.59185 -1.15871"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="3.65684 4.27912"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="2.26804 8.11516"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="1.69557 3.41499"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-0.990446 2.66956"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="1.06986 2.134"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2593.69" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2593.687314"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="72" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="639.809 237.492 0"/>
          <Point WireName="8:L1_h1" Position="402.243 205.502 0"/>
          <Point WireName="9:M1_m1" Position="255.208 187.011 0"/>
          <Point WireName="4:G3_g3" Position="626.146 366.569 0"/>
          <Point WireName="5:H3_l3" Position="471.879 350.481 0"/>
          <Point WireName="6:M3_m3" Position="244.73 321.153 0"/>
          <Point WireName="1:H5_h5" Position="540.368 495.496 0"/>
          <Point WireName="2:L5_i5" Position="344.544 466.812 0"/>
          <Point WireName="3:M5_m5" Position="226.928 449.924 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.619126"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.576707"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.81908"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="4.75592 -2.71702"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-6.24846 -3.28452"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.2767 -1.52567"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="6.81372 -6.88872"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.146689 -2.54678"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-2.03285 -0.632605"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-1.1482 -2.59921"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-6.49692 -4.86579"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-4.11384 -5.11073"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2593.77" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2593.765757"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="73" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="637.213 238.158 0"/>
          <Point WireName="8:L1_h1" Position="399.748 205.8 0"/>
          <Point WireName="9:M1_m1" Position="254.928 189.114 0"/>
          <Point WireName="4:G3_g3" Position="623.015 366.552 0"/>
          <Point WireName="5:H3_l3" Position="471.648 350.917 0"/>
          <Point WireName="6:M3_m3" Position="244.258 322.545 0"/>
          <Point WireName="1:H5_h5" Position="539.036 496.203 0"/>
          <Point WireName="2:L5_i5" Position="342.11 468.088 0"/>
          <Point WireName="3:M5_m5" Position="226.18 451.903 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.472642"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.922257"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.650735"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="8.27296 3.60019"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="0.434564 3.5558"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-1.47444 6.98063"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.0366 -1.22147"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="3.21655 3.48427"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="3.81712 7.19594"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="4.10892 3.95097"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-0.0332088 2.96528"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="1.70111 3.33841"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2593.84" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2593.843386"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="74" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="636.705 239.846 0"/>
          <Point WireName="8:L1_h1" Position="396.912 206.381 0"/>
          <Point WireName="9:M1_m1" Position="254.237 190.683 0"/>
          <Point WireName="4:G3_g3" Position="622.66 368.669 0"/>
          <Point WireName="5:H3_l3" Position="472.61 353.066 0"/>
          <Point WireName="6:M3_m3" Position="241.08 324 0"/>
          <Point WireName="1:H5_h5" Position="538.303 498.014 0"/>
          <Point WireName="2:L5_i5" Position="338.895 469.358 0"/>
          <Point WireName="3:M5_m5" Position="225.415 452.985 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.749132"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.634022"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="1.10413"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="8.9499 1.21073"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.37206 0.302165"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-0.95411 4.90681"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="11.0253 -3.16621"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="5.69291 1.76212"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="2.00862 5.02311"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="4.88142 1.78824"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-1.71292 0.48758"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="2.4639 0.807852"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2593.92" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2593.921371"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="75" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="635.135 241.141 0"/>
          <Point WireName="8:L1_h1" Position="392.52 208.154 0"/>
          <Point WireName="9:M1_m1" Position="252.473 192.004 0"/>
          <Point WireName="4:G3_g3" Position="621.112 369.87 0"/>
          <Point WireName="5:H3_l3" Position="473.515 355.13 0"/>
          <Point WireName="6:M3_m3" Position="239.52 325.803 0"/>
          <Point WireName="1:H5_h5" Position="536.769 499.397 0"/>
          <Point WireName="2:L5_i5" Position="334.457 470.378 0"/>
          <Point WireName="3:M5_m5" Position="223.292 454.298 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.648391"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.42768"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="1.11887"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="5.22629 1.98982"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-5.08652 1.2996"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-4.78112 4.66317"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="7.00483 -2.53066"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.59424 2.49706"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-1.93272 5.21143"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.571921 2.38076"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-6.78162 0.467034"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-2.3592 0.457214"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2594" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2594.000186"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="76" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="633.356 242.859 0"/>
          <Point WireName="8:L1_h1" Position="391.287 210.659 0"/>
          <Point WireName="9:M1_m1" Position="251.735 194.425 0"/>
          <Point WireName="4:G3_g3" Position="618.711 371.778 0"/>
          <Point WireName="5:H3_l3" Position="474.143 357.196 0"/>
          <Point WireName="6:M3_m3" Position="239.295 329.017 0"/>
          <Point WireName="1:H5_h5" Position="535.839 501.446 0"/>
          <Point WireName="2:L5_i5" Position="333.174 472.964 0"/>
          <Point WireName="3:M5_m5" Position="221.96 457.206 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.38235"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.591966"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.773406"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="7.88261 0.420631"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="0.438465 1.28279"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-1.09882 4.49755"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="9.30081 -3.89118"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="4.71611 1.25268"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="2.52401 5.85897"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="4.59849 1.29845"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-1.09373 0.573062"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="1.25168 0.81771"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2594.08" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2594.078443"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="77" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="632.379 245.797 0"/>
          <Point WireName="8:L1_h1" Position="386.602 211.451 0"/>
          <Point WireName="9:M1_m1" Position="251.391 194.521 0"/>
          <Point WireName="4:G3_g3" Position="617.851 374.573 0"/>
          <Point WireName="5:H3_l3" Position="475.799 358.481 0"/>
          <Point WireName="6:M3_m3" Position="239.153 330.334 0"/>
          <Point WireName="1:H5_h5" Position="535.762 503.352 0"/>
          <Point WireName="2:L5_i5" Position="331.46 473.372 0"/>
          <Point WireName="3:M5_m5" Position="222.21 458.236 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.618929"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.730275"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.85048"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="9.02019 -0.433634"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="0.478962 -1.40379"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="0.609696 0.706307"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.5319 -4.89841"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="5.90525 -1.65625"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="4.41166 3.27808"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="6.57855 -0.623317"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="1.2601 -2.61027"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="3.50778 -2.06014"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2594.16" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2594.156014"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="78" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="632.073 245.471 0"/>
          <Point WireName="8:L1_h1" Position="380.835 212.056 0"/>
          <Point WireName="9:M1_m1" Position="250.4 194.435 0"/>
          <Point WireName="4:G3_g3" Position="617.658 374.665 0"/>
          <Point WireName="5:H3_l3" Position="477.431 359.789 0"/>
          <Point WireName="6:M3_m3" Position="237.093 329.459 0"/>
          <Point WireName="1:H5_h5" Position="534.975 504.822 0"/>
          <Point WireName="2:L5_i5" Position="327.067 473.91 0"/>
          <Point WireName="3:M5_m5" Position="219.409 458.548 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.966254"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.527844"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.860878"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="6.99011 2.36164"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-5.11337 2.6163"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-2.12232 3.78108"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="8.64398 -1.69032"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="4.01728 2.52657"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="0.638918 5.55986"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="4.12249 3.96387"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-3.27027 1.28353"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-0.97628 1.40323"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2594.23" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2594.234300"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="79" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="631.073 244.685 0"/>
          <Point WireName="8:L1_h1" Position="380.416 211.843 0"/>
          <Point WireName="9:M1_m1" Position="250.697 194.999 0"/>
          <Point WireName="4:G3_g3" Position="615.962 374.911 0"/>
          <Point WireName="5:H3_l3" Position="479.585 360.113 0"/>
          <Point WireName="6:M3_m3" Position="236.547 331.86 0"/>
          <Point WireName="1:H5_h5" Position="533.93 504.832 0"/>
          <Point WireName="2:L5_i5" Position="326.203 473.994 0"/>
          <Point WireName="3:M5_m5" Position="218.869 458.439 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.381983"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.629412"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.29223"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="7.68762 -3.10478"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="0.865051 -1.84796"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-0.0167295 -0.674869"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="8.59149 -6.15384"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="3.59596 -2.5799"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="1.8478 2.91036"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="4.68613 -0.822606"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="1.27592 -3.08873"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="0.184498 -3.78649"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2594.31" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2594.312429"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="80" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="629.544 245.164 0"/>
          <Point WireName="8:L1_h1" Position="377.962 211.7 0"/>
          <Point WireName="9:M1_m1" Position="249.572 195.365 0"/>
          <Point WireName="4:G3_g3" Position="615.859 375.573 0"/>
          <Point WireName="5:H3_l3" Position="481.996 361.463 0"/>
          <Point WireName="6:M3_m3" Position="236.083 333.449 0"/>
          <Point WireName="1:H5_h5" Position="533.092 504.726 0"/>
          <Point WireName="2:L5_i5" Position="323.721 473.615 0"/>
          <Point WireName="3:M5_m5" Position="219.312 458.36 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.411626"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.887919"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.516703"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="9.85762 -2.71282"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="5.36577 -1.26232"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="2.43391 0.130256"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="12.3472 -5.55834"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="6.70553 -1.55025"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="5.11894 4.95987"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="7.84529 -0.886326"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="5.21434 -2.78435"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="4.52238 -3.38426"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2594.39" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2594.390814"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="81" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="629.645 244.818 0"/>
          <Point WireName="8:L1_h1" Position="374.78 212.602 0"/>
          <Point WireName="9:M1_m1" Position="248.933 196.309 0"/>
          <Point WireName="4:G3_g3" Position="615.5 375.379 0"/>
          <Point WireName="5:H3_l3" Position="483.048 361.977 0"/>
          <Point WireName="6:M3_m3" Position="235.559 334.148 0"/>
          <Point WireName="1:H5_h5" Position="532.611 504.798 0"/>
          <Point WireName="2:L5_i5" Position="321.626 474.209 0"/>
          <Point WireName="3:M5_m5" Position="218.581 458.997 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.207506"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.672976"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.140826"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="6.74907 -0.545267"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="0.652628 1.71958"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-1.25418 2.60652"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="8.51966 -3.29756"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.83503 0.871246"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="1.28661 7.1319"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="3.66416 1.41819"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="0.947489 -0.302975"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="0.224159 -1.33284"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2594.47" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2594.468386"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="82" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="629.215 245.402 0"/>
          <Point WireName="8:L1_h1" Position="371.286 212.569 0"/>
          <Point WireName="9:M1_m1" Position="249.049 196.774 0"/>
          <Point WireName="4:G3_g3" Position="614.537 375.441 0"/>
          <Point WireName="5:H3_l3" Position="483.841 361.643 0"/>
          <Point WireName="6:M3_m3" Position="234.71 334.215 0"/>
          <Point WireName="1:H5_h5" Position="531.268 504.476 0"/>
          <Point WireName="2:L5_i5" Position="319.387 474.138 0"/>
          <Point WireName="3:M5_m5" Position="218.033 459.43 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.682809"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.62423"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.419176"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="8.52221 0.516616"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-0.252145 2.15754"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="1.11608 3.46565"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="9.72596 -2.75557"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="5.62 0.962702"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="2.65921 7.59605"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="4.46554 1.56557"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="1.05517 0.0725042"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="1.86379 -0.499561"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2594.55" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2594.546800"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="83" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="629.223 246.354 0"/>
          <Point WireName="8:L1_h1" Position="371.224 212.407 0"/>
          <Point WireName="9:M1_m1" Position="249.555 197.05 0"/>
          <Point WireName="4:G3_g3" Position="614.147 375.722 0"/>
          <Point WireName="5:H3_l3" Position="485.226 361.783 0"/>
          <Point WireName="6:M3_m3" Position="235.052 333.763 0"/>
          <Point WireName="1:H5_h5" Position="530.591 504.533 0"/>
          <Point WireName="2:L5_i5" Position="319.186 474.232 0"/>
          <Point WireName="3:M5_m5" Position="218.729 459.904 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.5294"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.686495"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.382302"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="8.93178 -1.94207"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="1.79554 -0.74195"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="1.90586 0.962736"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="9.96052 -5.87097"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="5.76234 -2.33657"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="3.50759 4.37889"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="4.61639 -1.65642"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="3.16978 -2.54086"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="3.28879 -2.77815"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2594.62" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2594.624757"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="84" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="628.185 245.966 0"/>
          <Point WireName="8:L1_h1" Position="366.912 211.731 0"/>
          <Point WireName="9:M1_m1" Position="244.503 195.135 0"/>
          <Point WireName="4:G3_g3" Position="613.758 375.889 0"/>
          <Point WireName="5:H3_l3" Position="485.37 361.849 0"/>
          <Point WireName="6:M3_m3" Position="231.469 331.137 0"/>
          <Point WireName="1:H5_h5" Position="528.896 504.398 0"/>
          <Point WireName="2:L5_i5" Position="314.062 472.707 0"/>
          <Point WireName="3:M5_m5" Position="214.369 458.636 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.190704"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.574688"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.146826"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="7.52174 2.24767"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-0.599686 2.12316"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-3.3437 1.6506"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="8.60093 -1.22274"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.88715 1.2666"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-0.871681 4.25932"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="1.38159 2.26413"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-1.67726 -0.890855"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-2.46514 -1.6358"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2594.7" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2594.703357"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="85" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="625.817 244.247 0"/>
          <Point WireName="8:L1_h1" Position="362.934 210.933 0"/>
          <Point WireName="9:M1_m1" Position="244.95 196.543 0"/>
          <Point WireName="4:G3_g3" Position="611.094 374.798 0"/>
          <Point WireName="5:H3_l3" Position="486.484 361.171 0"/>
          <Point WireName="6:M3_m3" Position="231.925 331.891 0"/>
          <Point WireName="1:H5_h5" Position="528.036 503.133 0"/>
          <Point WireName="2:L5_i5" Position="311.002 473.386 0"/>
          <Point WireName="3:M5_m5" Position="216.095 460.507 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.552799"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.795116"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.786509"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="10.4207 -0.250935"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="2.65691 2.15169"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="2.17051 4.2118"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="11.8123 -3.01236"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="7.90117 0.258826"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="5.26001 6.24706"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="6.972 0.705666"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="3.23252 0.819222"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="5.54455 1.55143"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2594.78" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2594.780986"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="86" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="626.395 246.592 0"/>
          <Point WireName="8:L1_h1" Position="362.445 210.457 0"/>
          <Point WireName="9:M1_m1" Position="244.848 194.548 0"/>
          <Point WireName="4:G3_g3" Position="611.964 375.82 0"/>
          <Point WireName="5:H3_l3" Position="489.917 363.228 0"/>
          <Point WireName="6:M3_m3" Position="231.831 331.833 0"/>
          <Point WireName="1:H5_h5" Position="529.2 504.721 0"/>
          <Point WireName="2:L5_i5" Position="308.774 474.163 0"/>
          <Point WireName="3:M5_m5" Position="216.625 459.67 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.247317"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.661477"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.702091"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="8.94932 0.505775"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="3.58175 -0.452159"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="0.186801 -0.826016"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.2035 -3.65158"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="5.81766 -0.237331"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="2.85411 3.07362"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.25491 0.31689"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="0.823418 -0.858099"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="3.33336 -2.47449"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2594.86" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2594.859886"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="87" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="625.752 245.063 0"/>
          <Point WireName="8:L1_h1" Position="359.097 208.976 0"/>
          <Point WireName="9:M1_m1" Position="244.063 192.501 0"/>
          <Point WireName="4:G3_g3" Position="611.499 374.319 0"/>
          <Point WireName="5:H3_l3" Position="490.055 362.65 0"/>
          <Point WireName="6:M3_m3" Position="230.129 331.037 0"/>
          <Point WireName="1:H5_h5" Position="528.376 503.659 0"/>
          <Point WireName="2:L5_i5" Position="306.547 472.429 0"/>
          <Point WireName="3:M5_m5" Position="214.801 457.526 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.249591"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.707036"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.586004"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="9.27297 0.704601"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="2.48444 0.19746"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="0.282353 -0.829929"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.8211 -3.42447"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="5.5928 0.817892"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="2.1501 4.32147"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.61666 1.03397"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="0.911406 -0.467703"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="2.62409 -2.57493"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2594.94" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2594.937543"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="88" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="624.156 244.763 0"/>
          <Point WireName="8:L1_h1" Position="357.492 208.09 0"/>
          <Point WireName="9:M1_m1" Position="244.846 190.85 0"/>
          <Point WireName="4:G3_g3" Position="609.735 372.849 0"/>
          <Point WireName="5:H3_l3" Position="490.146 361.726 0"/>
          <Point WireName="6:M3_m3" Position="231.642 330.563 0"/>
          <Point WireName="1:H5_h5" Position="526.769 501.908 0"/>
          <Point WireName="2:L5_i5" Position="306.744 471.479 0"/>
          <Point WireName="3:M5_m5" Position="216.397 456.871 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.274276"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.841409"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.434347"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="8.18135 0.284673"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="3.87848 -0.453838"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="1.52442 -2.58754"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="9.56384 -5.0179"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="3.79175 -0.551614"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="4.12406 3.73722"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="4.50986 -0.840448"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="3.47885 -1.27509"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="4.68195 -3.34313"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2595.02" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2595.017586"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="89" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="626.008 243.689 0"/>
          <Point WireName="8:L1_h1" Position="359.213 209.336 0"/>
          <Point WireName="9:M1_m1" Position="246.658 192.228 0"/>
          <Point WireName="4:G3_g3" Position="611.88 372.027 0"/>
          <Point WireName="5:H3_l3" Position="492.417 362.043 0"/>
          <Point WireName="6:M3_m3" Position="233.657 331.92 0"/>
          <Point WireName="1:H5_h5" Position="529.339 501.846 0"/>
          <Point WireName="2:L5_i5" Position="308.978 472.687 0"/>
          <Point WireName="3:M5_m5" Position="218.314 458.096 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.633905"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.05999"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.849876"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="12.7553 -1.74124"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="7.23361 -0.142417"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="5.94767 -1.93994"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="14.4697 -6.77638"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="9.60848 -0.99118"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="8.78927 4.37837"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="9.86157 -1.78673"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="7.55957 -0.941017"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="9.28906 -2.81852"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2595.1" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2595.095014"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="90" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="627.191 243.092 0"/>
          <Point WireName="8:L1_h1" Position="358.313 208.557 0"/>
          <Point WireName="9:M1_m1" Position="244.818 192.333 0"/>
          <Point WireName="4:G3_g3" Position="614.34 372.295 0"/>
          <Point WireName="5:H3_l3" Position="494.866 361.598 0"/>
          <Point WireName="6:M3_m3" Position="232.329 332.574 0"/>
          <Point WireName="1:H5_h5" Position="531.228 501.027 0"/>
          <Point WireName="2:L5_i5" Position="308.191 471.91 0"/>
          <Point WireName="3:M5_m5" Position="215.757 457.07 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.226276"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.845974"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.154182"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="8.04009 -1.26037"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="2.37179 -0.433596"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-1.83486 -1.97586"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.6288 -5.48979"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="3.58627 -1.08209"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="1.11617 4.83286"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.03904 -1.8509"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="1.48177 -1.48152"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-0.0162134 -4.10408"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2595.17" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2595.172900"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="91" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="624.507 242.454 0"/>
          <Point WireName="8:L1_h1" Position="355.249 207.104 0"/>
          <Point WireName="9:M1_m1" Position="244.605 193.414 0"/>
          <Point WireName="4:G3_g3" Position="612.794 372.015 0"/>
          <Point WireName="5:H3_l3" Position="494.488 361.352 0"/>
          <Point WireName="6:M3_m3" Position="231.997 333.591 0"/>
          <Point WireName="1:H5_h5" Position="528.83 500.326 0"/>
          <Point WireName="2:L5_i5" Position="306.721 470.987 0"/>
          <Point WireName="3:M5_m5" Position="214.954 457.728 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.256635"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.969219"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.326669"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="7.80727 -1.84634"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="3.2432 -1.65584"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="0.474913 -0.861603"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="11.5427 -5.71794"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="4.51678 -1.43936"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="3.31447 5.88217"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.12181 -2.50276"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="3.62725 -2.22074"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="1.71982 -3.41363"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2595.25" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2595.251071"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="92" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="624.611 243.384 0"/>
          <Point WireName="8:L1_h1" Position="356.077 208.908 0"/>
          <Point WireName="9:M1_m1" Position="245.914 195.24 0"/>
          <Point WireName="4:G3_g3" Position="612.957 372.724 0"/>
          <Point WireName="5:H3_l3" Position="497.009 363.302 0"/>
          <Point WireName="6:M3_m3" Position="233.529 335.119 0"/>
          <Point WireName="1:H5_h5" Position="530.154 501.613 0"/>
          <Point WireName="2:L5_i5" Position="307.875 472.688 0"/>
          <Point WireName="3:M5_m5" Position="217.001 459.375 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.483494"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.994912"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.599365"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="10.3199 -1.13174"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="5.88805 0.61948"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="4.13394 1.82118"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="14.4567 -5.17638"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="10.3891 0.748162"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="7.5398 8.31486"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="9.52911 -1.15751"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="7.44307 0.121287"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="6.80226 -0.814563"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2595.33" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2595.329200"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="93" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="625.621 243.811 0"/>
          <Point WireName="8:L1_h1" Position="355.129 208.548 0"/>
          <Point WireName="9:M1_m1" Position="245.274 195.377 0"/>
          <Point WireName="4:G3_g3" Position="612.993 373.082 0"/>
          <Point WireName="5:H3_l3" Position="497.494 363.709 0"/>
          <Point WireName="6:M3_m3" Position="232.501 335.107 0"/>
          <Point WireName="1:H5_h5" Position="530.175 501.816 0"/>
          <Point WireName="2:L5_i5" Position="306.075 472.355 0"/>
          <Point WireName="3:M5_m5" Position="215.851 459.418 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.349452"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.811898"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.342045"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="7.04723 -2.5992"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="3.46889 -2.40784"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-0.702414 -1.53967"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="9.71415 -6.79417"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="3.3657 -1.66875"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="1.8194 4.72366"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="4.2909 -3.27665"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="2.56726 -3.19888"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="0.464045 -4.43041"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2595.41" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2595.406643"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="94" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="624.618 244.702 0"/>
          <Point WireName="8:L1_h1" Position="353.333 208.866 0"/>
          <Point WireName="9:M1_m1" Position="244.93 196 0"/>
          <Point WireName="4:G3_g3" Position="611.329 374.036 0"/>
          <Point WireName="5:H3_l3" Position="496.959 364.239 0"/>
          <Point WireName="6:M3_m3" Position="231.495 335.507 0"/>
          <Point WireName="1:H5_h5" Position="528.902 502.557 0"/>
          <Point WireName="2:L5_i5" Position="303.226 472.5 0"/>
          <Point WireName="3:M5_m5" Position="215.117 460.097 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.495322"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.947812"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.602694"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="10.7569 1.98289"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="5.67529 2.48879"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="3.52693 4.12804"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="13.1694 -2.0833"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="8.54397 3.10172"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="5.79415 10.2356"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="8.52048 1.51222"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="4.59541 1.72843"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="5.1176 1.42492"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2595.49" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2595.485171"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="95" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="624.065 245.745 0"/>
          <Point WireName="8:L1_h1" Position="349.853 208.85 0"/>
          <Point WireName="9:M1_m1" Position="244.526 197 0"/>
          <Point WireName="4:G3_g3" Position="610.277 375.7 0"/>
          <Point WireName="5:H3_l3" Position="497.974 366.322 0"/>
          <Point WireName="6:M3_m3" Position="230.534 335.035 0"/>
          <Point WireName="1:H5_h5" Position="526.33 504.292 0"/>
          <Point WireName="2:L5_i5" Position="300.923 473.121 0"/>
          <Point WireName="3:M5_m5" Position="214.751 460.097 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.369032"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.814698"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.332634"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="9.16089 1.42179"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="3.76369 0.71209"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="2.16227 2.82507"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.8782 -2.06377"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="5.95055 3.01235"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="3.67534 7.41948"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="4.52617 1.44628"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="2.94679 0.405095"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="3.3978 -0.958614"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2595.56" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2595.563257"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="96" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="623.214 244.541 0"/>
          <Point WireName="8:L1_h1" Position="345.584 208.211 0"/>
          <Point WireName="9:M1_m1" Position="242.304 197.346 0"/>
          <Point WireName="4:G3_g3" Position="609.424 375.058 0"/>
          <Point WireName="5:H3_l3" Position="499.602 366.047 0"/>
          <Point WireName="6:M3_m3" Position="230.085 335.844 0"/>
          <Point WireName="1:H5_h5" Position="525.948 503.777 0"/>
          <Point WireName="2:L5_i5" Position="298.763 472.815 0"/>
          <Point WireName="3:M5_m5" Position="213.763 460.789 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.200855"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.86228"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.274433"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="8.45259 -0.252213"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="2.67323 0.563641"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-0.100519 3.43286"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.3958 -3.15855"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="4.68438 2.05612"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="3.41389 8.50747"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="4.7127 0.617597"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="3.73687 0.565791"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="2.82546 0.0301633"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2595.64" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2595.641543"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="97" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="622.646 245.259 0"/>
          <Point WireName="8:L1_h1" Position="344.088 206.857 0"/>
          <Point WireName="9:M1_m1" Position="243.209 196.083 0"/>
          <Point WireName="4:G3_g3" Position="609.721 374.759 0"/>
          <Point WireName="5:H3_l3" Position="501.937 365.825 0"/>
          <Point WireName="6:M3_m3" Position="229.141 334.655 0"/>
          <Point WireName="1:H5_h5" Position="527.328 503.726 0"/>
          <Point WireName="2:L5_i5" Position="294.683 470.862 0"/>
          <Point WireName="3:M5_m5" Position="213.395 459.455 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.36056"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.833807"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.547002"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="8.23045 -1.21898"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="4.12438 -2.92666"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="1.29047 -0.591935"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.729 -5.19973"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="4.77774 -0.518686"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="2.64599 4.49959"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.84252 -1.41192"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="1.48826 -3.75372"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="2.32323 -4.18015"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2595.72" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2595.719014"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="98" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="621.89 243.863 0"/>
          <Point WireName="8:L1_h1" Position="341.964 205.957 0"/>
          <Point WireName="9:M1_m1" Position="240.811 196.207 0"/>
          <Point WireName="4:G3_g3" Position="608.702 373.715 0"/>
          <Point WireName="5:H3_l3" Position="502.346 364.602 0"/>
          <Point WireName="6:M3_m3" Position="229.106 334.292 0"/>
          <Point WireName="1:H5_h5" Position="525.217 502.923 0"/>
          <Point WireName="2:L5_i5" Position="292.47 470.461 0"/>
          <Point WireName="3:M5_m5" Position="213.047 459.561 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.348905"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.898742"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.735804"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="9.82894 -0.197196"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="4.98739 -1.03466"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="1.23614 2.34066"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="12.1838 -3.80281"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="7.18448 0.741335"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="5.07465 6.96724"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="6.32284 0.311993"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="2.28645 -1.33083"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="4.55857 -1.22189"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2595.8" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2595.796843"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="99" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="622.37 244.326 0"/>
          <Point WireName="8:L1_h1" Position="338.92 206.097 0"/>
          <Point WireName="9:M1_m1" Position="242 196 0"/>
          <Point WireName="4:G3_g3" Position="608.78 374.014 0"/>
          <Point WireName="5:H3_l3" Position="504.488 365.864 0"/>
          <Point WireName="6:M3_m3" Position="229.78 334.358 0"/>
          <Point WireName="1:H5_h5" Position="526.014 502.933 0"/>
          <Point WireName="2:L5_i5" Position="292.739 470.53 0"/>
          <Point WireName="3:M5_m5" Position="213.442 459.114 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.327913"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.912827"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.441769"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="8.79972 -2.4313"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="3.17416 -2.86548"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="0.768683 -0.104949"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.9025 -6.20089"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="4.96331 -0.970807"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="4.24145 4.79501"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.88566 -2.29693"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="3.53921 -3.2851"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="3.59624 -3.90644"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2595.87" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2595.874671"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="100" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="622.555 243.001 0"/>
          <Point WireName="8:L1_h1" Position="336.183 203.649 0"/>
          <Point WireName="9:M1_m1" Position="240.627 193.371 0"/>
          <Point WireName="4:G3_g3" Position="608.757 373.148 0"/>
          <Point WireName="5:H3_l3" Position="504.966 364.81 0"/>
          <Point WireName="6:M3_m3" Position="227.542 332.949 0"/>
          <Point WireName="1:H5_h5" Position="525.304 501.301 0"/>
          <Point WireName="2:L5_i5" Position="290.443 468.703 0"/>
          <Point WireName="3:M5_m5" Position="210.54 458.381 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.546649"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.923992"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.476202"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="11.5397 -1.78327"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="3.02069 -3.67763"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="2.01488 -1.20918"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="13.2784 -5.10015"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="8.01131 -0.156202"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="4.46541 4.9046"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="7.42796 -2.04372"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="3.35724 -3.52828"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="2.99992 -3.12655"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2595.95" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2595.952857"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="101" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="621.768 242.318 0"/>
          <Point WireName="8:L1_h1" Position="332.555 204.446 0"/>
          <Point WireName="9:M1_m1" Position="240.925 195.294 0"/>
          <Point WireName="4:G3_g3" Position="606.934 372.515 0"/>
          <Point WireName="5:H3_l3" Position="505.259 365.683 0"/>
          <Point WireName="6:M3_m3" Position="228.085 333.75 0"/>
          <Point WireName="1:H5_h5" Position="524.042 502.116 0"/>
          <Point WireName="2:L5_i5" Position="289.717 469.771 0"/>
          <Point WireName="3:M5_m5" Position="211.51 459.815 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.323662"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.924322"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.3069"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="7.60428 -3.01687"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-0.0889556 -2.55531"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-0.930374 0.655415"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="8.49203 -6.29048"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.599 -0.215889"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="1.95182 5.64153"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="3.37313 -1.7092"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="2.87526 -2.21494"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="1.09888 -1.76282"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2596.03" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2596.030543"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="102" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="621.235 242.78 0"/>
          <Point WireName="8:L1_h1" Position="332.818 205.559 0"/>
          <Point WireName="9:M1_m1" Position="240.921 196 0"/>
          <Point WireName="4:G3_g3" Position="607.565 373.006 0"/>
          <Point WireName="5:H3_l3" Position="506.047 366.768 0"/>
          <Point WireName="6:M3_m3" Position="227.123 334.34 0"/>
          <Point WireName="1:H5_h5" Position="524.631 503.575 0"/>
          <Point WireName="2:L5_i5" Position="288.924 470.51 0"/>
          <Point WireName="3:M5_m5" Position="210.473 459.978 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.774479"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.27966"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.75142"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="14.5987 -4.20987"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="8.08944 -3.38963"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="6.72873 -0.731441"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="16.5374 -7.47358"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="9.78424 -0.92308"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="8.53919 4.12022"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="11.2862 -2.01601"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="9.74369 -3.48252"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="7.49836 -3.73078"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2596.11" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2596.109214"/>
        </TrackedFrame>
      </Frame>
    </ValidationData>
    <CalibrationData>
      <Frame Index="0" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="592.1 195.808 0"/>
          <Point WireName="8:L1_h1" Position="498.569 187.81 0"/>
          <Point WireName="9:M1_m1" Position="208.028 175.915 0"/>
          <Point WireName="4:G3_g3" Position="584.254 324.58 0"/>
          <Point WireName="5:H3_l3" Position="288.568 312.016 0"/>
          <Point WireName="6:M3_m3" Position="203.753 308.829 0"/>
          <Point WireName="1:H5_h5" Position="514.388 461.689 0"/>
          <Point WireName="2:L5_i5" Position="438.79 456.423 0"/>
          <Point WireName="3:M5_m5" Position="194.347 441.71 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="498.569 187.81 0 1" PositionInProbeFrame="24.8858 7.84206 0.7266 1"/>
          <MiddleWire PositionInImageFrame="288.568 312.016 0 1" PositionInProbeFrame="34.0736 24.3626 0.793687 1"/>
          <MiddleWire PositionInImageFrame="438.79 456.423 0 1" PositionInProbeFrame="44.7682 12.5356 0.0463263 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.643378"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.27758"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.6451"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-4.00874 2.82419"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-8.49452 0.212156"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-14.3584 5.53301"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-4.9526 -2.89965"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-4.40864 2.45144"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-11.7312 3.95136"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-5.63016 3.48"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-7.62354 2.66579"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-14.2356 2.3359"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2572.91" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2572.905343"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="1" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="590.81 196.953 0"/>
          <Point WireName="8:L1_h1" Position="497.185 188.564 0"/>
          <Point WireName="9:M1_m1" Position="206.594 174.468 0"/>
          <Point WireName="4:G3_g3" Position="583.274 325.611 0"/>
          <Point WireName="5:H3_l3" Position="288.046 311.735 0"/>
          <Point WireName="6:M3_m3" Position="201.995 308.503 0"/>
          <Point WireName="1:H5_h5" Position="513.334 462.281 0"/>
          <Point WireName="2:L5_i5" Position="437.306 456.919 0"/>
          <Point WireName="3:M5_m5" Position="192.844 441.112 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="497.185 188.564 0 1" PositionInProbeFrame="24.9725 8.09113 0.711149 1"/>
          <MiddleWire PositionInImageFrame="288.046 311.735 0 1" PositionInProbeFrame="34.1553 24.5173 0.950627 1"/>
          <MiddleWire PositionInImageFrame="437.306 456.919 0 1" PositionInProbeFrame="44.8505 12.8015 0.0986835 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.526621"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.31561"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.496612"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-2.25931 2.84355"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-6.72157 -0.166965"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-12.7261 2.90609"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-2.89725 -2.99899"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.85377 0.998068"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-10.4267 2.43987"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-3.64644 2.92812"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-6.034 2.00909"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-12.6785 0.549277"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2572.98" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2572.983529"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="2" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="589.619 194.816 0"/>
          <Point WireName="8:L1_h1" Position="494.818 186.527 0"/>
          <Point WireName="9:M1_m1" Position="206.625 174.364 0"/>
          <Point WireName="4:G3_g3" Position="584.348 322.843 0"/>
          <Point WireName="5:H3_l3" Position="288.226 310.517 0"/>
          <Point WireName="6:M3_m3" Position="202.084 307.548 0"/>
          <Point WireName="1:H5_h5" Position="511.751 458.698 0"/>
          <Point WireName="2:L5_i5" Position="434.243 455 0"/>
          <Point WireName="3:M5_m5" Position="193.748 440.267 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="494.818 186.527 0 1" PositionInProbeFrame="24.9439 8.02043 0.730987 1"/>
          <MiddleWire PositionInImageFrame="288.226 310.517 0 1" PositionInProbeFrame="34.1639 24.3431 0.759159 1"/>
          <MiddleWire PositionInImageFrame="434.243 455 0 1" PositionInProbeFrame="44.8098 12.748 0.267961 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.756504"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.26601"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.805104"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-5.78527 1.10701"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-10.0448 -1.83098"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-14.896 2.7535"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-4.27667 -5.34351"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-5.15188 -0.219522"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-12.658 1.45926"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-7.78068 -0.283512"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-10.4249 0.443351"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-14.215 -0.298827"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2573.06" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2573.061657"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="3" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="590.177 195.311 0"/>
          <Point WireName="8:L1_h1" Position="494.807 187.95 0"/>
          <Point WireName="9:M1_m1" Position="205.254 175.713 0"/>
          <Point WireName="4:G3_g3" Position="583.093 324.01 0"/>
          <Point WireName="5:H3_l3" Position="285.738 311.881 0"/>
          <Point WireName="6:M3_m3" Position="200.871 307.933 0"/>
          <Point WireName="1:H5_h5" Position="511.569 461.664 0"/>
          <Point WireName="2:L5_i5" Position="434.08 456.835 0"/>
          <Point WireName="3:M5_m5" Position="190.152 441.064 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="494.807 187.95 0 1" PositionInProbeFrame="24.7894 8.20563 0.804058 1"/>
          <MiddleWire PositionInImageFrame="285.738 311.881 0 1" PositionInProbeFrame="34.0175 24.6323 0.638329 1"/>
          <MiddleWire PositionInImageFrame="434.08 456.835 0 1" PositionInProbeFrame="44.6701 12.876 0.164695 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.668207"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.1536"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.744448"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-2.8991 3.62629"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-8.16315 1.58984"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-13.9425 6.12235"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-3.20634 -2.15282"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-4.86504 3.19217"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-11.5486 3.8645"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-5.64053 4.70565"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-8.59185 4.28143"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-15.4907 2.51811"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2573.14" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2573.140300"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="4" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="590.093 195.715 0"/>
          <Point WireName="8:L1_h1" Position="495.324 187.959 0"/>
          <Point WireName="9:M1_m1" Position="207.326 174.606 0"/>
          <Point WireName="4:G3_g3" Position="582.608 324.659 0"/>
          <Point WireName="5:H3_l3" Position="289.159 311.346 0"/>
          <Point WireName="6:M3_m3" Position="201.97 309.252 0"/>
          <Point WireName="1:H5_h5" Position="511.194 461.297 0"/>
          <Point WireName="2:L5_i5" Position="433.703 456.383 0"/>
          <Point WireName="3:M5_m5" Position="194.943 441.169 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="495.324 187.959 0 1" PositionInProbeFrame="24.8833 8.15585 0.998313 1"/>
          <MiddleWire PositionInImageFrame="289.159 311.346 0 1" PositionInProbeFrame="34.0772 24.3725 1.2178 1"/>
          <MiddleWire PositionInImageFrame="433.703 456.383 0 1" PositionInProbeFrame="44.7367 12.936 0.677132 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.803734"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.57202"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.931986"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-3.42924 2.45624"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-9.34964 0.0662054"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-12.415 3.92368"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-3.99391 -3.09733"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.666638 1.51529"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-10.8513 4.07182"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-6.19121 2.80657"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-10.2883 2.32505"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-10.959 1.49186"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2573.22" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2573.218129"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="5" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="591.741 195.822 0"/>
          <Point WireName="8:L1_h1" Position="496.838 188.412 0"/>
          <Point WireName="9:M1_m1" Position="207.243 176.586 0"/>
          <Point WireName="4:G3_g3" Position="584.459 324.773 0"/>
          <Point WireName="5:H3_l3" Position="288.781 313.43 0"/>
          <Point WireName="6:M3_m3" Position="201.941 311.063 0"/>
          <Point WireName="1:H5_h5" Position="512.991 462.053 0"/>
          <Point WireName="2:L5_i5" Position="435.982 457.43 0"/>
          <Point WireName="3:M5_m5" Position="194.478 442.993 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="496.838 188.412 0 1" PositionInProbeFrame="24.8666 8.13557 0.550385 1"/>
          <MiddleWire PositionInImageFrame="288.781 313.43 0 1" PositionInProbeFrame="34.0429 24.4473 0.66995 1"/>
          <MiddleWire PositionInImageFrame="435.982 457.43 0 1" PositionInProbeFrame="44.7296 12.8864 0.0518004 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.434831"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.15557"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.581815"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-1.98931 3.08517"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-5.63224 1.31109"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-12.7818 6.92566"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-2.2171 -2.4533"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-3.99206 4.35214"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-11.0292 6.91269"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-4.34636 4.183"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-6.11525 4.20569"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-11.4382 4.35257"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2573.3" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2573.296014"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="6" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="591.709 198.807 0"/>
          <Point WireName="8:L1_h1" Position="496.529 190.62 0"/>
          <Point WireName="9:M1_m1" Position="210.983 179.267 0"/>
          <Point WireName="4:G3_g3" Position="584.99 327.294 0"/>
          <Point WireName="5:H3_l3" Position="292.106 315.468 0"/>
          <Point WireName="6:M3_m3" Position="205.848 313.864 0"/>
          <Point WireName="1:H5_h5" Position="513.036 463.543 0"/>
          <Point WireName="2:L5_i5" Position="436.294 459.269 0"/>
          <Point WireName="3:M5_m5" Position="199.379 445.905 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="496.529 190.62 0 1" PositionInProbeFrame="24.9228 8.02288 0.962438 1"/>
          <MiddleWire PositionInImageFrame="292.106 315.468 0 1" PositionInProbeFrame="34.1081 24.2355 0.914192 1"/>
          <MiddleWire PositionInImageFrame="436.294 459.269 0 1" PositionInProbeFrame="44.7853 12.7578 0.462686 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.82609"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.32745"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.836324"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-4.43659 4.80178"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-9.60249 2.22336"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-11.4552 8.54672"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-4.0296 -1.19895"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.61036 5.37438"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-9.46461 8.65568"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-6.57291 4.44203"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-9.05117 4.79613"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-8.80749 6.20798"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2573.37" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2573.374057"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="7" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="594.732 200.994 0"/>
          <Point WireName="8:L1_h1" Position="496.385 192.682 0"/>
          <Point WireName="9:M1_m1" Position="212.335 180.156 0"/>
          <Point WireName="4:G3_g3" Position="588.657 328.989 0"/>
          <Point WireName="5:H3_l3" Position="297.992 316.851 0"/>
          <Point WireName="6:M3_m3" Position="207.18 314.308 0"/>
          <Point WireName="1:H5_h5" Position="516.402 465.079 0"/>
          <Point WireName="2:L5_i5" Position="435.41 460.369 0"/>
          <Point WireName="3:M5_m5" Position="197.736 447.85 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="496.385 192.682 0 1" PositionInProbeFrame="25.227 8.11614 1.07776 1"/>
          <MiddleWire PositionInImageFrame="297.992 316.851 0 1" PositionInProbeFrame="34.4626 23.7682 1.26043 1"/>
          <MiddleWire PositionInImageFrame="435.41 460.369 0 1" PositionInProbeFrame="45.0839 12.8239 0.775129 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.84746"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.55067"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.977123"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-2.84995 2.90327"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-9.20816 0.0789535"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-11.3981 4.3656"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-2.07646 -3.5934"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.928699 1.78626"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-9.70541 4.02586"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-5.17614 1.7218"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-10.3496 1.53417"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-12.3008 3.07638"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2573.45" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2573.452543"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="8" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="596.045 201.624 0"/>
          <Point WireName="8:L1_h1" Position="493.978 192.774 0"/>
          <Point WireName="9:M1_m1" Position="212.461 177.74 0"/>
          <Point WireName="4:G3_g3" Position="588.805 329.311 0"/>
          <Point WireName="5:H3_l3" Position="303.558 315.95 0"/>
          <Point WireName="6:M3_m3" Position="207.449 313.263 0"/>
          <Point WireName="1:H5_h5" Position="516.658 465.951 0"/>
          <Point WireName="2:L5_i5" Position="433.501 460.48 0"/>
          <Point WireName="3:M5_m5" Position="197.651 446.991 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="493.978 192.774 0 1" PositionInProbeFrame="25.2691 8.42178 1.01482 1"/>
          <MiddleWire PositionInImageFrame="303.558 315.95 0 1" PositionInProbeFrame="34.5086 23.3874 1.41353 1"/>
          <MiddleWire PositionInImageFrame="433.501 460.48 0 1" PositionInProbeFrame="45.1328 13.0491 0.564255 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.741316"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.64239"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.769475"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-1.0716 2.74737"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-7.52885 -0.286129"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-10.8884 1.60108"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-1.37049 -4.02901"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.71564 0.211436"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-8.95826 2.66025"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-4.28107 1.93728"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-8.6538 1.25879"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-11.8149 1.92479"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2573.53" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2573.530343"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="9" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="594.044 200.549 0"/>
          <Point WireName="8:L1_h1" Position="489.268 192.91 0"/>
          <Point WireName="9:M1_m1" Position="212.78 179.638 0"/>
          <Point WireName="4:G3_g3" Position="588.685 329.037 0"/>
          <Point WireName="5:H3_l3" Position="307.311 317.132 0"/>
          <Point WireName="6:M3_m3" Position="208.02 315.028 0"/>
          <Point WireName="1:H5_h5" Position="516.156 465.698 0"/>
          <Point WireName="2:L5_i5" Position="428.367 460.323 0"/>
          <Point WireName="3:M5_m5" Position="200.361 447.445 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="489.268 192.91 0 1" PositionInProbeFrame="25.2336 8.52329 0.958248 1"/>
          <MiddleWire PositionInImageFrame="307.311 317.132 0 1" PositionInProbeFrame="34.4911 22.9752 1.31035 1"/>
          <MiddleWire PositionInImageFrame="428.367 460.323 0 1" PositionInProbeFrame="45.0436 13.3097 1.11677 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.861997"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.59891"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="1.31604"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-5.03751 1.93168"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-10.6917 0.410229"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-12.5937 4.08642"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-3.38167 -4.0242"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.496592 1.67692"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-10.3401 5.03288"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-6.61247 2.03663"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-12.8081 1.69815"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-10.9841 3.00568"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2573.61" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2573.609043"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="10" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="595.995 202.575 0"/>
          <Point WireName="8:L1_h1" Position="489.01 195.192 0"/>
          <Point WireName="9:M1_m1" Position="213.381 182.247 0"/>
          <Point WireName="4:G3_g3" Position="590.987 331.049 0"/>
          <Point WireName="5:H3_l3" Position="309.252 319.944 0"/>
          <Point WireName="6:M3_m3" Position="208.471 317.761 0"/>
          <Point WireName="1:H5_h5" Position="517.612 466.343 0"/>
          <Point WireName="2:L5_i5" Position="428.735 462.571 0"/>
          <Point WireName="3:M5_m5" Position="201.791 449.536 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="489.01 195.192 0 1" PositionInProbeFrame="25.3456 8.62614 0.688142 1"/>
          <MiddleWire PositionInImageFrame="309.252 319.944 0 1" PositionInProbeFrame="34.6335 22.8552 0.866589 1"/>
          <MiddleWire PositionInImageFrame="428.735 462.571 0 1" PositionInProbeFrame="45.1669 13.3398 0.743943 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.63605"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.21595"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.995514"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-3.72706 2.64579"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-8.20673 1.52866"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-12.6714 5.16023"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-1.81759 -3.31943"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-2.2062 2.77502"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-10.6636 6.23592"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-5.99718 1.34338"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-10.5878 2.72331"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-10.4268 3.57195"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2573.69" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2573.686900"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="11" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="596.468 206.11 0"/>
          <Point WireName="8:L1_h1" Position="487.718 197.709 0"/>
          <Point WireName="9:M1_m1" Position="212.077 183.667 0"/>
          <Point WireName="4:G3_g3" Position="590.942 333.782 0"/>
          <Point WireName="5:H3_l3" Position="309.881 322.189 0"/>
          <Point WireName="6:M3_m3" Position="206.992 319.821 0"/>
          <Point WireName="1:H5_h5" Position="517.803 469.334 0"/>
          <Point WireName="2:L5_i5" Position="427.871 464.893 0"/>
          <Point WireName="3:M5_m5" Position="200.425 451.245 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="487.718 197.709 0 1" PositionInProbeFrame="25.4865 8.68923 0.586402 1"/>
          <MiddleWire PositionInImageFrame="309.881 322.189 0 1" PositionInProbeFrame="34.783 22.6798 0.799139 1"/>
          <MiddleWire PositionInImageFrame="427.871 464.893 0 1" PositionInProbeFrame="45.3149 13.3542 0.533175 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.635348"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.24684"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.902008"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-3.78352 4.2941"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-8.16506 2.28404"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-14.5159 4.73204"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-2.39864 -2.45565"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-4.25412 3.04767"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-12.6905 6.46384"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-6.3502 2.48748"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-10.4256 3.30424"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-12.3457 3.46602"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2573.77" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2573.765657"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="12" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="595.014 207.686 0"/>
          <Point WireName="8:L1_h1" Position="484.721 198.453 0"/>
          <Point WireName="9:M1_m1" Position="212.24 183.577 0"/>
          <Point WireName="4:G3_g3" Position="589.052 334.895 0"/>
          <Point WireName="5:H3_l3" Position="310.033 322.278 0"/>
          <Point WireName="6:M3_m3" Position="206.57 319.731 0"/>
          <Point WireName="1:H5_h5" Position="515.71 469.93 0"/>
          <Point WireName="2:L5_i5" Position="426.13 464.924 0"/>
          <Point WireName="3:M5_m5" Position="199.185 452.019 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="484.721 198.453 0 1" PositionInProbeFrame="25.6894 9.03692 0.776707 1"/>
          <MiddleWire PositionInImageFrame="310.033 322.278 0 1" PositionInProbeFrame="34.9973 22.8088 0.818684 1"/>
          <MiddleWire PositionInImageFrame="426.13 464.924 0 1" PositionInProbeFrame="45.5438 13.567 0.411769 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.634309"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.14486"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.727524"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-2.77772 2.78568"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-7.94774 0.0847406"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-11.9247 1.89258"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-1.71842 -4.43603"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-2.32983 0.246145"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-10.5738 3.61595"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-5.76835 0.0378476"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-9.0526 0.394582"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-10.9376 1.4739"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2573.84" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2573.843686"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="13" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="594.857 208.211 0"/>
          <Point WireName="8:L1_h1" Position="481.253 199.46 0"/>
          <Point WireName="9:M1_m1" Position="213.481 185.571 0"/>
          <Point WireName="4:G3_g3" Position="589.389 335.299 0"/>
          <Point WireName="5:H3_l3" Position="311.308 324.322 0"/>
          <Point WireName="6:M3_m3" Position="208.343 321.294 0"/>
          <Point WireName="1:H5_h5" Position="515.264 471.033 0"/>
          <Point WireName="2:L5_i5" Position="424.193 465.327 0"/>
          <Point WireName="3:M5_m5" Position="199.055 454.643 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="481.253 199.46 0 1" PositionInProbeFrame="25.6206 9.24341 1.2881 1"/>
          <MiddleWire PositionInImageFrame="311.308 324.322 0 1" PositionInProbeFrame="34.9425 22.7792 0.660919 1"/>
          <MiddleWire PositionInImageFrame="424.193 465.327 0 1" PositionInProbeFrame="45.4846 13.6749 0.614338 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="1.11647"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.0076"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.905794"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-3.71057 3.28008"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-11.7548 1.42692"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-11.5858 5.0469"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-1.8394 -4.01117"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-2.56901 3.13623"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-9.3841 6.39132"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-6.37503 1.41272"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-10.504 1.3872"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-11.3322 5.36158"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2573.92" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2573.921586"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="14" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="596.426 209.575 0"/>
          <Point WireName="8:L1_h1" Position="483.616 201.422 0"/>
          <Point WireName="9:M1_m1" Position="213.365 187.003 0"/>
          <Point WireName="4:G3_g3" Position="591.074 336.753 0"/>
          <Point WireName="5:H3_l3" Position="313.593 325.799 0"/>
          <Point WireName="6:M3_m3" Position="208.147 322.168 0"/>
          <Point WireName="1:H5_h5" Position="518.288 472.935 0"/>
          <Point WireName="2:L5_i5" Position="425.588 466.979 0"/>
          <Point WireName="3:M5_m5" Position="197.949 456.033 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="483.616 201.422 0 1" PositionInProbeFrame="25.978 9.46459 0.738433 1"/>
          <MiddleWire PositionInImageFrame="313.593 325.799 0 1" PositionInProbeFrame="35.2917 22.9163 0.64321 1"/>
          <MiddleWire PositionInImageFrame="425.588 466.979 0 1" PositionInProbeFrame="45.8228 13.9951 0.372468 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.432868"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.79143"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.433857"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="1.65227 0.560443"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.59362 -0.74183"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.8502 1.77928"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="3.45906 -6.65146"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.36696 -0.0672759"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-5.91001 2.55434"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.0914653 -0.895051"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-4.16019 -1.2176"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-8.94893 2.02937"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2574" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2573.999743"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="15" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="594.632 209.49 0"/>
          <Point WireName="8:L1_h1" Position="482.149 200.897 0"/>
          <Point WireName="9:M1_m1" Position="213.205 187.307 0"/>
          <Point WireName="4:G3_g3" Position="589.355 338.177 0"/>
          <Point WireName="5:H3_l3" Position="315.634 326.138 0"/>
          <Point WireName="6:M3_m3" Position="207.983 322.193 0"/>
          <Point WireName="1:H5_h5" Position="517.356 472.924 0"/>
          <Point WireName="2:L5_i5" Position="420.424 466.55 0"/>
          <Point WireName="3:M5_m5" Position="198.253 454.015 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="482.149 200.897 0 1" PositionInProbeFrame="25.7946 9.24367 0.536512 1"/>
          <MiddleWire PositionInImageFrame="315.634 326.138 0 1" PositionInProbeFrame="35.0928 22.4632 0.819292 1"/>
          <MiddleWire PositionInImageFrame="420.424 466.55 0 1" PositionInProbeFrame="45.5635 14.0882 1.10911 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.507965"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.10518"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="1.25189"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-3.18308 3.02693"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-6.64403 1.42229"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-11.0557 4.79013"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-1.25014 -2.67434"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.1009 2.84184"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-9.06822 5.2868"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-3.7807 1.6748"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-11.1871 1.03873"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-11.5882 2.72047"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2574.08" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2574.078143"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="16" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="595.089 209.132 0"/>
          <Point WireName="8:L1_h1" Position="482.609 200.23 0"/>
          <Point WireName="9:M1_m1" Position="214.852 185.71 0"/>
          <Point WireName="4:G3_g3" Position="589.559 338.307 0"/>
          <Point WireName="5:H3_l3" Position="319.21 325.458 0"/>
          <Point WireName="6:M3_m3" Position="209.291 321.978 0"/>
          <Point WireName="1:H5_h5" Position="517.116 472.75 0"/>
          <Point WireName="2:L5_i5" Position="421.138 465.742 0"/>
          <Point WireName="3:M5_m5" Position="199.729 452.658 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="482.609 200.23 0 1" PositionInProbeFrame="25.9491 9.22923 0.362747 1"/>
          <MiddleWire PositionInImageFrame="319.21 325.458 0 1" PositionInProbeFrame="35.2487 22.2029 0.933133 1"/>
          <MiddleWire PositionInImageFrame="421.138 465.742 0 1" PositionInProbeFrame="45.7334 14.0081 0.750273 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.426458"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.15712"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.942886"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-3.31826 0.762034"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-5.40041 -1.11552"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-10.0502 1.10664"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-1.73004 -4.44237"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.0523845 0.0183285"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-8.49294 2.9955"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-4.80412 -0.41746"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-10.0252 -1.65073"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-10.9366 -0.704461"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2574.16" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2574.155857"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="17" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="597.438 209.106 0"/>
          <Point WireName="8:L1_h1" Position="483.214 200.464 0"/>
          <Point WireName="9:M1_m1" Position="216.059 185.568 0"/>
          <Point WireName="4:G3_g3" Position="591.041 338.414 0"/>
          <Point WireName="5:H3_l3" Position="321.127 325.44 0"/>
          <Point WireName="6:M3_m3" Position="210.711 321.75 0"/>
          <Point WireName="1:H5_h5" Position="519.547 472.361 0"/>
          <Point WireName="2:L5_i5" Position="422.217 466.052 0"/>
          <Point WireName="3:M5_m5" Position="201.244 452.016 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="483.214 200.464 0 1" PositionInProbeFrame="25.8679 9.49842 0.265074 1"/>
          <MiddleWire PositionInImageFrame="321.127 325.44 0 1" PositionInProbeFrame="35.1674 22.3432 0.685205 1"/>
          <MiddleWire PositionInImageFrame="422.217 466.052 0 1" PositionInProbeFrame="45.648 14.2746 0.640142 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.114254"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.814002"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.679713"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="1.00168 1.67877"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-0.923135 0.34081"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-6.90254 2.43182"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="1.88074 -3.3785"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.92004 1.20533"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-4.97303 4.24908"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-0.0896479 0.252042"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-5.19317 -0.0581011"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-7.16319 0.150146"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2574.23" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2574.234286"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="18" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="597.853 209.096 0"/>
          <Point WireName="8:L1_h1" Position="483.566 201.318 0"/>
          <Point WireName="9:M1_m1" Position="216.42 186.221 0"/>
          <Point WireName="4:G3_g3" Position="591.43 338.408 0"/>
          <Point WireName="5:H3_l3" Position="321.358 326.291 0"/>
          <Point WireName="6:M3_m3" Position="211.382 322.121 0"/>
          <Point WireName="1:H5_h5" Position="519.246 472.994 0"/>
          <Point WireName="2:L5_i5" Position="421.685 466.956 0"/>
          <Point WireName="3:M5_m5" Position="201.86 452.456 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="483.566 201.318 0 1" PositionInProbeFrame="25.8651 9.05665 0.36193 1"/>
          <MiddleWire PositionInImageFrame="321.358 326.291 0 1" PositionInProbeFrame="35.1768 21.9222 0.711286 1"/>
          <MiddleWire PositionInImageFrame="421.685 466.956 0 1" PositionInProbeFrame="45.6412 13.8522 0.822228 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.52185"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.0448"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="1.07328"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-4.04178 1.69169"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-6.56238 1.093"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-12.0047 2.80866"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-3.29496 -3.36196"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-2.99052 1.89115"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-9.8729 4.34416"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-6.06327 0.8585"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-11.7131 0.725376"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-12.224 0.314488"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2574.31" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2574.312171"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="19" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="598.718 208.933 0"/>
          <Point WireName="8:L1_h1" Position="484.421 200.741 0"/>
          <Point WireName="9:M1_m1" Position="216.385 186.519 0"/>
          <Point WireName="4:G3_g3" Position="592.419 338.336 0"/>
          <Point WireName="5:H3_l3" Position="322.611 326.956 0"/>
          <Point WireName="6:M3_m3" Position="210.99 323.246 0"/>
          <Point WireName="1:H5_h5" Position="520.632 472.582 0"/>
          <Point WireName="2:L5_i5" Position="422.719 466.862 0"/>
          <Point WireName="3:M5_m5" Position="201.373 453.633 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="484.421 200.741 0 1" PositionInProbeFrame="25.7457 9.37398 0.448637 1"/>
          <MiddleWire PositionInImageFrame="322.611 326.956 0 1" PositionInProbeFrame="35.0614 22.143 1.0149 1"/>
          <MiddleWire PositionInImageFrame="422.719 466.862 0 1" PositionInProbeFrame="45.5268 14.1509 0.916482 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.243569"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.18997"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.993231"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="1.03269 3.21557"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-2.28336 2.03868"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.84619 4.40608"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="1.77681 -1.76537"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="3.08659 3.99023"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-6.19698 6.74853"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-0.724503 2.03036"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-7.39726 2.07705"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-8.77127 2.75042"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2574.39" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2574.390686"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="20" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="598.969 209.843 0"/>
          <Point WireName="8:L1_h1" Position="484.565 199.525 0"/>
          <Point WireName="9:M1_m1" Position="216.823 185.672 0"/>
          <Point WireName="4:G3_g3" Position="592.587 338.999 0"/>
          <Point WireName="5:H3_l3" Position="323.957 325.923 0"/>
          <Point WireName="6:M3_m3" Position="211.8 322.208 0"/>
          <Point WireName="1:H5_h5" Position="520.561 472.299 0"/>
          <Point WireName="2:L5_i5" Position="423.396 466.24 0"/>
          <Point WireName="3:M5_m5" Position="201.827 453.01 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="484.565 199.525 0 1" PositionInProbeFrame="25.822 9.28002 0.431918 1"/>
          <MiddleWire PositionInImageFrame="323.957 325.923 0 1" PositionInProbeFrame="35.1341 21.9728 1.0388 1"/>
          <MiddleWire PositionInImageFrame="423.396 466.24 0 1" PositionInProbeFrame="45.615 14.0026 0.698722 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.236686"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.1965"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.805411"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-0.183531 3.03393"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.2066 -0.186803"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-8.88956 2.65659"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="0.522731 -2.17603"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.44924 1.98666"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-6.82391 4.8268"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-2.17467 0.723524"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-7.64835 0.506237"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-9.70838 1.26187"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2574.48" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2574.482871"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="21" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="599.375 209.392 0"/>
          <Point WireName="8:L1_h1" Position="480.812 199.993 0"/>
          <Point WireName="9:M1_m1" Position="217.24 185.361 0"/>
          <Point WireName="4:G3_g3" Position="592.509 338.357 0"/>
          <Point WireName="5:H3_l3" Position="325.5 325.819 0"/>
          <Point WireName="6:M3_m3" Position="212.627 321.519 0"/>
          <Point WireName="1:H5_h5" Position="519.95 471.497 0"/>
          <Point WireName="2:L5_i5" Position="423.162 466.407 0"/>
          <Point WireName="3:M5_m5" Position="202.787 452.673 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="480.812 199.993 0 1" PositionInProbeFrame="25.8682 9.4256 0.614978 1"/>
          <MiddleWire PositionInImageFrame="325.5 325.819 0 1" PositionInProbeFrame="35.2227 21.7415 0.696414 1"/>
          <MiddleWire PositionInImageFrame="423.162 466.407 0 1" PositionInProbeFrame="45.711 13.8648 0.209551 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.473266"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.925584"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.578883"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-1.85216 1.50213"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-6.21485 -0.536298"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-10.5931 1.53899"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-1.5695 -3.88048"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.27277 0.811508"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-8.05712 3.34918"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-4.74712 -1.07663"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-7.5451 -0.107617"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-10.7487 0.156158"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2574.57" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2574.574471"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="22" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="599.907 208.822 0"/>
          <Point WireName="8:L1_h1" Position="479.796 199.719 0"/>
          <Point WireName="9:M1_m1" Position="215.699 184.58 0"/>
          <Point WireName="4:G3_g3" Position="593.351 337.495 0"/>
          <Point WireName="5:H3_l3" Position="326.429 324.996 0"/>
          <Point WireName="6:M3_m3" Position="212.406 319.413 0"/>
          <Point WireName="1:H5_h5" Position="519.97 470.93 0"/>
          <Point WireName="2:L5_i5" Position="422.173 466.168 0"/>
          <Point WireName="3:M5_m5" Position="203.921 449.725 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="479.796 199.719 0 1" PositionInProbeFrame="25.8778 9.52022 0.728641 1"/>
          <MiddleWire PositionInImageFrame="326.429 324.996 0 1" PositionInProbeFrame="35.2564 21.6868 0.775182 1"/>
          <MiddleWire PositionInImageFrame="422.173 466.168 0 1" PositionInProbeFrame="45.7171 13.9613 0.428507 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.546828"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.976233"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.678589"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-0.951698 0.830224"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-6.72536 -1.05375"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-11.7741 0.164004"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-0.53433 -4.84512"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.520787 -0.489313"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-8.09376 0.64856"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-4.71025 -1.82815"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-8.27503 -0.64096"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-9.60395 -3.38744"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2574.66" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2574.664914"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="23" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="599.662 205.967 0"/>
          <Point WireName="8:L1_h1" Position="479.001 196.294 0"/>
          <Point WireName="9:M1_m1" Position="216.429 184.654 0"/>
          <Point WireName="4:G3_g3" Position="594.811 333.574 0"/>
          <Point WireName="5:H3_l3" Position="329.516 323.61 0"/>
          <Point WireName="6:M3_m3" Position="214.331 319.256 0"/>
          <Point WireName="1:H5_h5" Position="521.794 468.326 0"/>
          <Point WireName="2:L5_i5" Position="422.611 463.748 0"/>
          <Point WireName="3:M5_m5" Position="206.71 449.551 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="479.001 196.294 0 1" PositionInProbeFrame="25.4164 9.55668 0.501676 1"/>
          <MiddleWire PositionInImageFrame="329.516 323.61 0 1" PositionInProbeFrame="34.8086 21.5403 0.608174 1"/>
          <MiddleWire PositionInImageFrame="422.611 463.748 0 1" PositionInProbeFrame="45.2433 14.0421 0.412883 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.454308"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.842246"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.645405"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-1.76559 4.36454"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-5.74313 1.97876"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-11.578 6.37349"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="0.28605 -2.37682"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.436262 4.18297"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-6.77362 6.62633"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-3.59176 1.91361"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-6.74978 3.33266"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-7.49287 2.57313"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2574.82" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2574.819155"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="24" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="600.385 205.423 0"/>
          <Point WireName="8:L1_h1" Position="477.711 195.61 0"/>
          <Point WireName="9:M1_m1" Position="217.807 182.163 0"/>
          <Point WireName="4:G3_g3" Position="596.268 332.75 0"/>
          <Point WireName="5:H3_l3" Position="331.309 322.01 0"/>
          <Point WireName="6:M3_m3" Position="213.853 318.129 0"/>
          <Point WireName="1:H5_h5" Position="522.634 468.075 0"/>
          <Point WireName="2:L5_i5" Position="422.122 462.488 0"/>
          <Point WireName="3:M5_m5" Position="207.585 448.31 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="477.711 195.61 0 1" PositionInProbeFrame="25.5255 9.46316 0.671 1"/>
          <MiddleWire PositionInImageFrame="331.309 322.01 0 1" PositionInProbeFrame="34.9759 21.1179 0.684231 1"/>
          <MiddleWire PositionInImageFrame="422.122 462.488 0 1" PositionInProbeFrame="45.3726 13.8237 0.517803 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.679412"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.999623"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.845153"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-4.29519 2.51161"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-9.15915 -0.35353"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-13.3882 1.27876"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-1.91209 -4.53009"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-3.43702 0.266224"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-10.843 2.87474"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-6.7996 0.0969489"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-10.3845 0.226182"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-10.6113 -1.31355"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2574.91" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2574.908446"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="25" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="599.887 204.43 0"/>
          <Point WireName="8:L1_h1" Position="476.681 194.354 0"/>
          <Point WireName="9:M1_m1" Position="218.827 181.022 0"/>
          <Point WireName="4:G3_g3" Position="595.768 331.467 0"/>
          <Point WireName="5:H3_l3" Position="332.807 320.961 0"/>
          <Point WireName="6:M3_m3" Position="214.263 317.31 0"/>
          <Point WireName="1:H5_h5" Position="522.502 467.331 0"/>
          <Point WireName="2:L5_i5" Position="420.036 460.899 0"/>
          <Point WireName="3:M5_m5" Position="208.269 448.019 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="476.681 194.354 0 1" PositionInProbeFrame="25.5416 9.97169 0.658819 1"/>
          <MiddleWire PositionInImageFrame="332.807 320.961 0 1" PositionInProbeFrame="34.9708 21.4599 0.684296 1"/>
          <MiddleWire PositionInImageFrame="420.036 460.899 0 1" PositionInProbeFrame="45.3558 14.4703 0.816203 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.393257"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.766196"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.843865"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="0.547906 0.946937"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.86908 -1.78766"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.13358 0.616274"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="3.22948 -6.36801"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.33436 -0.676406"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-4.89864 2.55272"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-1.00806 -1.00911"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-5.77353 -1.4026"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-4.09239 -1.08949"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2575" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2574.996739"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="26" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="600.661 204.422 0"/>
          <Point WireName="8:L1_h1" Position="476.882 194.879 0"/>
          <Point WireName="9:M1_m1" Position="218.971 180.459 0"/>
          <Point WireName="4:G3_g3" Position="596.515 331.737 0"/>
          <Point WireName="5:H3_l3" Position="335.323 321.279 0"/>
          <Point WireName="6:M3_m3" Position="215.734 316.043 0"/>
          <Point WireName="1:H5_h5" Position="523.005 467.561 0"/>
          <Point WireName="2:L5_i5" Position="419.654 461.28 0"/>
          <Point WireName="3:M5_m5" Position="207.403 447.754 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="476.882 194.879 0 1" PositionInProbeFrame="25.4207 9.9836 0.501948 1"/>
          <MiddleWire PositionInImageFrame="335.323 321.279 0 1" PositionInProbeFrame="34.8488 21.34 0.639232 1"/>
          <MiddleWire PositionInImageFrame="419.654 461.28 0 1" PositionInProbeFrame="45.2327 14.4897 0.671323 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.233943"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.707804"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.714537"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="1.11929 2.63804"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-2.62013 0.535886"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.24785 1.81425"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="3.76213 -4.39066"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.99067 1.29183"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-3.69669 3.05324"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-0.737758 0.94518"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-5.32382 0.785419"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-5.2384 0.42015"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2575.08" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2575.083056"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="27" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="601.426 202.517 0"/>
          <Point WireName="8:L1_h1" Position="474.77 192.487 0"/>
          <Point WireName="9:M1_m1" Position="218.506 181.236 0"/>
          <Point WireName="4:G3_g3" Position="596.829 330.405 0"/>
          <Point WireName="5:H3_l3" Position="336.971 320.993 0"/>
          <Point WireName="6:M3_m3" Position="215.223 315.434 0"/>
          <Point WireName="1:H5_h5" Position="523.37 466 0"/>
          <Point WireName="2:L5_i5" Position="418.059 459.9 0"/>
          <Point WireName="3:M5_m5" Position="206.464 446.587 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="474.77 192.487 0 1" PositionInProbeFrame="25.4667 9.85584 0.258639 1"/>
          <MiddleWire PositionInImageFrame="336.971 320.993 0 1" PositionInProbeFrame="34.9318 20.8531 0.282089 1"/>
          <MiddleWire PositionInImageFrame="418.059 459.9 0 1" PositionInProbeFrame="45.2926 14.2603 0.302608 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.455116"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.581355"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.636286"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-2.28846 0.283523"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-4.8967 -2.22118"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-11.8347 1.65079"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-0.249734 -6.16043"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-3.86803 -0.0291927"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-8.48283 1.51707"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-4.84469 -1.12344"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-8.16017 -1.03639"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-10.6066 -1.66318"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2575.17" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2575.168190"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="28" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="601.288 202.128 0"/>
          <Point WireName="8:L1_h1" Position="471.894 191.452 0"/>
          <Point WireName="9:M1_m1" Position="219.851 179.566 0"/>
          <Point WireName="4:G3_g3" Position="595.964 329.699 0"/>
          <Point WireName="5:H3_l3" Position="340.799 319.52 0"/>
          <Point WireName="6:M3_m3" Position="214.475 315.059 0"/>
          <Point WireName="1:H5_h5" Position="523.594 464.733 0"/>
          <Point WireName="2:L5_i5" Position="417.241 458.095 0"/>
          <Point WireName="3:M5_m5" Position="207.12 444.907 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="471.894 191.452 0 1" PositionInProbeFrame="25.3405 10.2845 0.326878 1"/>
          <MiddleWire PositionInImageFrame="340.799 319.52 0 1" PositionInProbeFrame="34.8363 20.6549 0.528714 1"/>
          <MiddleWire PositionInImageFrame="417.241 458.095 0 1" PositionInProbeFrame="45.1907 14.5189 0.0782116 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.252372"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.676582"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.37947"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-0.245258 1.49715"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-2.87993 -1.60308"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-8.29251 1.25147"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="0.953858 -5.2572"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.893147 -0.296217"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-7.14611 2.41918"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-2.66173 -0.829119"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-4.81907 -1.23965"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-7.97797 -2.05873"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2575.25" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2575.252151"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="29" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="602.415 200.753 0"/>
          <Point WireName="8:L1_h1" Position="470.889 191.313 0"/>
          <Point WireName="9:M1_m1" Position="218.801 178.722 0"/>
          <Point WireName="4:G3_g3" Position="596.381 328.871 0"/>
          <Point WireName="5:H3_l3" Position="341.881 318.825 0"/>
          <Point WireName="6:M3_m3" Position="213.597 314.179 0"/>
          <Point WireName="1:H5_h5" Position="523.773 464.002 0"/>
          <Point WireName="2:L5_i5" Position="415.709 457.653 0"/>
          <Point WireName="3:M5_m5" Position="206.321 444.23 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="470.889 191.313 0 1" PositionInProbeFrame="25.1707 10.388 0.498234 1"/>
          <MiddleWire PositionInImageFrame="341.881 318.825 0 1" PositionInProbeFrame="34.6661 20.5456 0.715351 1"/>
          <MiddleWire PositionInImageFrame="415.709 457.653 0 1" PositionInProbeFrame="45.0125 14.645 0.324924 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.282907"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.853782"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.494056"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="0.97056 2.07677"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.59591 0.371269"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-9.30112 2.78965"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="1.57956 -4.12225"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.0271867 1.24101"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-7.86238 3.92918"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-2.16271 0.482171"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-5.85051 0.49174"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-8.49562 -0.337227"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2575.34" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2575.335826"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="30" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="601.125 199.345 0"/>
          <Point WireName="8:L1_h1" Position="469.227 190.713 0"/>
          <Point WireName="9:M1_m1" Position="219.493 178.82 0"/>
          <Point WireName="4:G3_g3" Position="595.917 327.628 0"/>
          <Point WireName="5:H3_l3" Position="343.093 318.605 0"/>
          <Point WireName="6:M3_m3" Position="214.213 314.209 0"/>
          <Point WireName="1:H5_h5" Position="522.622 462.775 0"/>
          <Point WireName="2:L5_i5" Position="413.591 457.344 0"/>
          <Point WireName="3:M5_m5" Position="205.258 444.494 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="469.227 190.713 0 1" PositionInProbeFrame="25.2687 10.4369 0.357672 1"/>
          <MiddleWire PositionInImageFrame="343.093 318.605 0 1" PositionInProbeFrame="34.7643 20.4475 0.527736 1"/>
          <MiddleWire PositionInImageFrame="413.591 457.344 0 1" PositionInProbeFrame="45.1043 14.7069 0.171352 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.306479"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.684805"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.503418"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-0.74018 -0.750956"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.84488 -1.39749"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-9.06214 1.86807"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="0.796889 -6.75689"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.24978 -0.232502"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-7.59746 2.96771"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-3.53521 -2.04094"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-6.54806 -0.899907"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-9.80746 -1.03578"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2575.42" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2575.417521"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="31" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="600.797 200.187 0"/>
          <Point WireName="8:L1_h1" Position="467.266 190.675 0"/>
          <Point WireName="9:M1_m1" Position="218.651 179.275 0"/>
          <Point WireName="4:G3_g3" Position="595.634 328.152 0"/>
          <Point WireName="5:H3_l3" Position="345.193 319.326 0"/>
          <Point WireName="6:M3_m3" Position="214.07 315.46 0"/>
          <Point WireName="1:H5_h5" Position="523.459 462.323 0"/>
          <Point WireName="2:L5_i5" Position="412.587 457.68 0"/>
          <Point WireName="3:M5_m5" Position="206.024 445.345 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="467.266 190.675 0 1" PositionInProbeFrame="25.5134 10.589 0.149859 1"/>
          <MiddleWire PositionInImageFrame="345.193 319.326 0 1" PositionInProbeFrame="35.0442 20.2765 0.407684 1"/>
          <MiddleWire PositionInImageFrame="412.587 457.68 0 1" PositionInProbeFrame="45.3523 14.8282 0.0950979 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.473898"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.634286"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.51746"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-0.690423 -2.80375"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-2.72731 -4.51137"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-9.5258 -1.55948"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="0.564475 -9.14735"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-2.10187 -3.26764"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-7.68854 0.316465"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-2.97387 -5.59161"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-5.73733 -3.81905"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-9.31752 -4.10727"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2575.5" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2575.499670"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="32" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="600.286 201.668 0"/>
          <Point WireName="8:L1_h1" Position="463.965 191.209 0"/>
          <Point WireName="9:M1_m1" Position="219.266 179.518 0"/>
          <Point WireName="4:G3_g3" Position="595.618 329.632 0"/>
          <Point WireName="5:H3_l3" Position="348.142 320.045 0"/>
          <Point WireName="6:M3_m3" Position="214.19 315.718 0"/>
          <Point WireName="1:H5_h5" Position="523.329 464.205 0"/>
          <Point WireName="2:L5_i5" Position="411.749 458.315 0"/>
          <Point WireName="3:M5_m5" Position="206.626 446.007 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="463.965 191.209 0 1" PositionInProbeFrame="25.1236 10.9247 0.471392 1"/>
          <MiddleWire PositionInImageFrame="348.142 320.045 0 1" PositionInProbeFrame="34.6626 20.1538 0.670058 1"/>
          <MiddleWire PositionInImageFrame="411.749 458.315 0 1" PositionInProbeFrame="44.977 15.0345 0.128816 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.297163"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.775638"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.353739"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-0.0812428 3.27017"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.75909 0.965766"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.83248 4.0697"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="1.91561 -3.06478"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.00077 2.50797"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-6.2431 5.97178"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-1.49719 1.03499"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-4.1601 1.84182"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-7.14212 1.96176"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2575.58" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2575.579606"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="33" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="599.787 202.55 0"/>
          <Point WireName="8:L1_h1" Position="462.312 191.777 0"/>
          <Point WireName="9:M1_m1" Position="220.026 179.505 0"/>
          <Point WireName="4:G3_g3" Position="595.548 330.621 0"/>
          <Point WireName="5:H3_l3" Position="351.057 320.366 0"/>
          <Point WireName="6:M3_m3" Position="215.403 315.384 0"/>
          <Point WireName="1:H5_h5" Position="523.095 465.538 0"/>
          <Point WireName="2:L5_i5" Position="410.448 458.676 0"/>
          <Point WireName="3:M5_m5" Position="207.235 446.429 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="462.312 191.777 0 1" PositionInProbeFrame="25.3368 11.0713 0.55242 1"/>
          <MiddleWire PositionInImageFrame="351.057 320.366 0 1" PositionInProbeFrame="34.9067 19.9826 0.795096 1"/>
          <MiddleWire PositionInImageFrame="410.448 458.676 0 1" PositionInProbeFrame="45.1971 15.1213 0.202714 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.346019"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.843298"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.379432"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-0.318918 1.44642"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-4.10257 -1.39272"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-6.80095 0.552549"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="1.83501 -4.78122"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.57673 -0.483581"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-5.03129 2.13313"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-2.01143 -0.470711"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-4.72586 -0.808861"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-6.80667 -1.12052"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2575.66" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2575.659001"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="34" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="601.461 202.15 0"/>
          <Point WireName="8:L1_h1" Position="460.75 191.407 0"/>
          <Point WireName="9:M1_m1" Position="220.24 178.513 0"/>
          <Point WireName="4:G3_g3" Position="597.263 330 0"/>
          <Point WireName="5:H3_l3" Position="352.537 319.802 0"/>
          <Point WireName="6:M3_m3" Position="215.049 314.058 0"/>
          <Point WireName="1:H5_h5" Position="523.964 465.104 0"/>
          <Point WireName="2:L5_i5" Position="408.037 458.555 0"/>
          <Point WireName="3:M5_m5" Position="207.623 444.387 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="460.75 191.407 0 1" PositionInProbeFrame="25.2406 11.3624 0.440681 1"/>
          <MiddleWire PositionInImageFrame="352.537 319.802 0 1" PositionInProbeFrame="34.8208 19.9977 0.428508 1"/>
          <MiddleWire PositionInImageFrame="408.037 458.555 0 1" PositionInProbeFrame="45.0821 15.4745 0.289124 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.161984"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.452898"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.352044"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="2.34343 2.00567"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.41114 -0.343239"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.61838 1.24554"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="4.76315 -4.41931"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.83731 0.20195"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-4.19186 2.51493"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.292352 0.221986"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-3.14515 0.566972"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-4.99983 -1.43151"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2575.74" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2575.736996"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="35" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="601.393 200.326 0"/>
          <Point WireName="8:L1_h1" Position="458.367 189.544 0"/>
          <Point WireName="9:M1_m1" Position="219.876 177.871 0"/>
          <Point WireName="4:G3_g3" Position="596.826 328.049 0"/>
          <Point WireName="5:H3_l3" Position="355.461 318.437 0"/>
          <Point WireName="6:M3_m3" Position="214.857 313.091 0"/>
          <Point WireName="1:H5_h5" Position="523.321 462.811 0"/>
          <Point WireName="2:L5_i5" Position="405.655 456.305 0"/>
          <Point WireName="3:M5_m5" Position="208.891 443.362 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="458.367 189.544 0 1" PositionInProbeFrame="25.1402 11.3963 0.160199 1"/>
          <MiddleWire PositionInImageFrame="355.461 318.437 0 1" PositionInProbeFrame="34.7568 19.5792 0.276193 1"/>
          <MiddleWire PositionInImageFrame="405.655 456.305 0 1" PositionInProbeFrame="44.9835 15.4757 0.146067 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.237172"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.393136"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.376378"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="0.439195 1.93664"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.719 -0.590301"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.77234 1.35695"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="2.17249 -4.62262"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.52039 -0.306819"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-6.49199 2.29532"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-2.81607 -0.49642"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-4.88305 -0.228375"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-6.15807 -1.71629"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2575.81" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2575.813981"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="36" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="601.178 199.079 0"/>
          <Point WireName="8:L1_h1" Position="455.6 187.671 0"/>
          <Point WireName="9:M1_m1" Position="220.013 175.534 0"/>
          <Point WireName="4:G3_g3" Position="596.78 326.936 0"/>
          <Point WireName="5:H3_l3" Position="357.901 317.239 0"/>
          <Point WireName="6:M3_m3" Position="215.277 310.898 0"/>
          <Point WireName="1:H5_h5" Position="524.209 461.372 0"/>
          <Point WireName="2:L5_i5" Position="404.195 454.3 0"/>
          <Point WireName="3:M5_m5" Position="209.39 441.484 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="455.6 187.671 0 1" PositionInProbeFrame="24.7343 11.5113 0.43884 1"/>
          <MiddleWire PositionInImageFrame="357.901 317.239 0 1" PositionInProbeFrame="34.3802 19.3012 0.484339 1"/>
          <MiddleWire PositionInImageFrame="404.195 454.3 0 1" PositionInProbeFrame="44.5812 15.5358 0.465067 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.406913"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.65907"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.677874"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-0.93976 5.99455"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-4.68327 2.7458"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-8.74687 3.92784"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="0.851317 -0.432"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.22467 3.49346"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-7.29285 5.00776"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-3.30431 3.2993"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-6.96685 2.91993"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-6.99066 1.30991"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2575.89" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2575.889897"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="37" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="601.161 196.915 0"/>
          <Point WireName="8:L1_h1" Position="452.497 186.191 0"/>
          <Point WireName="9:M1_m1" Position="220.168 175.521 0"/>
          <Point WireName="4:G3_g3" Position="596.857 324.514 0"/>
          <Point WireName="5:H3_l3" Position="360.023 316.106 0"/>
          <Point WireName="6:M3_m3" Position="215.745 309.889 0"/>
          <Point WireName="1:H5_h5" Position="523.963 459.683 0"/>
          <Point WireName="2:L5_i5" Position="400.833 452.315 0"/>
          <Point WireName="3:M5_m5" Position="209.171 440.612 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="452.497 186.191 0 1" PositionInProbeFrame="24.6745 11.6561 0.227875 1"/>
          <MiddleWire PositionInImageFrame="360.023 316.106 0 1" PositionInProbeFrame="34.3598 19.045 0.0239914 1"/>
          <MiddleWire PositionInImageFrame="400.833 452.315 0 1" PositionInProbeFrame="44.5216 15.6466 0.352085 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.444584"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.483537"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.691506"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-2.29776 4.83937"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-4.76606 2.26446"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-9.89206 4.26086"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-0.633874 -1.83205"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-5.38217 2.69836"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-8.3471 4.35912"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-5.32684 2.53646"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-8.46473 1.85762"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-8.95266 0.811393"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2575.97" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2575.965215"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="38" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="602.17 195.175 0"/>
          <Point WireName="8:L1_h1" Position="450.451 185.049 0"/>
          <Point WireName="9:M1_m1" Position="220.161 176.016 0"/>
          <Point WireName="4:G3_g3" Position="597.438 323.586 0"/>
          <Point WireName="5:H3_l3" Position="362.683 314.731 0"/>
          <Point WireName="6:M3_m3" Position="216.303 308.74 0"/>
          <Point WireName="1:H5_h5" Position="524.713 458.541 0"/>
          <Point WireName="2:L5_i5" Position="399.589 451.258 0"/>
          <Point WireName="3:M5_m5" Position="209.324 439.507 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="450.451 185.049 0 1" PositionInProbeFrame="24.5919 12.2041 0.642379 1"/>
          <MiddleWire PositionInImageFrame="362.683 314.731 0 1" PositionInProbeFrame="34.2963 19.2263 0.359297 1"/>
          <MiddleWire PositionInImageFrame="399.589 451.258 0 1" PositionInProbeFrame="44.4425 16.1325 0.761025 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.408038"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.390868"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.829829"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="3.05758 3.84119"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-2.482 1.91206"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.56955 5.61933"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="4.33762 -2.03046"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.77682 2.13419"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-3.41483 4.05984"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-0.143823 2.1303"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-5.48527 1.56438"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-4.38101 0.544135"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2576.04" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2576.038860"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="39" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="602.133 193.703 0"/>
          <Point WireName="8:L1_h1" Position="450.163 183.087 0"/>
          <Point WireName="9:M1_m1" Position="220.169 172.603 0"/>
          <Point WireName="4:G3_g3" Position="597.164 322.31 0"/>
          <Point WireName="5:H3_l3" Position="365.712 312.956 0"/>
          <Point WireName="6:M3_m3" Position="216.5 307.05 0"/>
          <Point WireName="1:H5_h5" Position="525.654 456.74 0"/>
          <Point WireName="2:L5_i5" Position="399.259 449.359 0"/>
          <Point WireName="3:M5_m5" Position="210.164 438.14 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="450.163 183.087 0 1" PositionInProbeFrame="24.6549 12.1237 0.31023 1"/>
          <MiddleWire PositionInImageFrame="365.712 312.956 0 1" PositionInProbeFrame="34.361 18.8717 0.423511 1"/>
          <MiddleWire PositionInImageFrame="399.259 449.359 0 1" PositionInProbeFrame="44.4976 16.1071 0.603151 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.14127"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.439229"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.674356"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="1.68182 1.81664"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.81903 -0.611626"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-6.90404 1.30782"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="2.59935 -3.8507"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.757983 -0.54253"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-4.68589 1.48108"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-0.794018 -0.264076"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-5.45592 -0.931327"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-5.13528 -1.70346"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2576.11" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2576.112540"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="40" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="601.841 192.128 0"/>
          <Point WireName="8:L1_h1" Position="448.073 181.31 0"/>
          <Point WireName="9:M1_m1" Position="220.285 172.222 0"/>
          <Point WireName="4:G3_g3" Position="596.578 320.455 0"/>
          <Point WireName="5:H3_l3" Position="368.943 311.923 0"/>
          <Point WireName="6:M3_m3" Position="217.554 306.51 0"/>
          <Point WireName="1:H5_h5" Position="525.983 455.215 0"/>
          <Point WireName="2:L5_i5" Position="397.142 448.179 0"/>
          <Point WireName="3:M5_m5" Position="210.863 436.819 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="448.073 181.31 0 1" PositionInProbeFrame="24.5127 12.4112 -0.0423668 1"/>
          <MiddleWire PositionInImageFrame="368.943 311.923 0 1" PositionInProbeFrame="34.2363 18.7706 0.180345 1"/>
          <MiddleWire PositionInImageFrame="397.142 448.179 0 1" PositionInProbeFrame="44.3488 16.4236 0.430028 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.313494"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.16022"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.473866"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="2.90877 2.33506"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="1.70125 -0.178443"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.22451 2.75702"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="3.44808 -3.59853"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.10634 0.133618"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-2.15397 2.78458"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.892056 0.289864"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-2.88877 0.0614037"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-3.04312 -1.16659"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2576.19" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2576.191562"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="41" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="602.183 190.813 0"/>
          <Point WireName="8:L1_h1" Position="442.092 179.274 0"/>
          <Point WireName="9:M1_m1" Position="218.722 170.288 0"/>
          <Point WireName="4:G3_g3" Position="597.179 318.959 0"/>
          <Point WireName="5:H3_l3" Position="370.461 310.786 0"/>
          <Point WireName="6:M3_m3" Position="216.551 305.099 0"/>
          <Point WireName="1:H5_h5" Position="525.9 454.139 0"/>
          <Point WireName="2:L5_i5" Position="394.037 446.614 0"/>
          <Point WireName="3:M5_m5" Position="209.52 434.99 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="442.092 179.274 0 1" PositionInProbeFrame="24.2391 12.8556 0.733781 1"/>
          <MiddleWire PositionInImageFrame="370.461 310.786 0 1" PositionInProbeFrame="34.0147 18.6291 0.313445 1"/>
          <MiddleWire PositionInImageFrame="394.037 446.614 0 1" PositionInProbeFrame="44.1023 16.6148 0.788021 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.484945"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.324974"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.855251"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="3.55732 4.2529"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.36902 0.89834"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-6.55211 3.67803"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="4.19186 -1.85334"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.67785 1.95314"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-3.08335 4.23625"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.777781 2.3981"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-5.24472 1.59776"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-4.47527 -0.125146"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2576.27" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2576.271371"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="42" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="601.268 188.681 0"/>
          <Point WireName="8:L1_h1" Position="441.013 177.851 0"/>
          <Point WireName="9:M1_m1" Position="219.04 170.182 0"/>
          <Point WireName="4:G3_g3" Position="596.897 316.915 0"/>
          <Point WireName="5:H3_l3" Position="371.444 309.807 0"/>
          <Point WireName="6:M3_m3" Position="216.718 304.927 0"/>
          <Point WireName="1:H5_h5" Position="525.718 452.262 0"/>
          <Point WireName="2:L5_i5" Position="393.749 445.351 0"/>
          <Point WireName="3:M5_m5" Position="209.942 434.704 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="441.013 177.851 0 1" PositionInProbeFrame="24.0234 12.8072 0.376297 1"/>
          <MiddleWire PositionInImageFrame="371.444 309.807 0 1" PositionInProbeFrame="33.8187 18.4239 0.037612 1"/>
          <MiddleWire PositionInImageFrame="393.749 445.351 0 1" PositionInProbeFrame="43.8988 16.4882 0.428128 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.296589"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.305238"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.609142"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="1.27261 5.62296"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-2.903 2.64119"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.48815 5.90271"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="2.2077 -0.417259"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.74217 3.61198"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-4.50303 6.37337"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-1.42014 3.78524"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-5.4668 3.30663"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-5.97325 1.87648"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2576.35" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2576.350671"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="43" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="601.397 188.151 0"/>
          <Point WireName="8:L1_h1" Position="440.877 176.904 0"/>
          <Point WireName="9:M1_m1" Position="219.507 169.44 0"/>
          <Point WireName="4:G3_g3" Position="597.136 316.043 0"/>
          <Point WireName="5:H3_l3" Position="372.65 308.733 0"/>
          <Point WireName="6:M3_m3" Position="217.271 304.001 0"/>
          <Point WireName="1:H5_h5" Position="526.293 451.29 0"/>
          <Point WireName="2:L5_i5" Position="394.581 444.124 0"/>
          <Point WireName="3:M5_m5" Position="210.655 433.91 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="440.877 176.904 0 1" PositionInProbeFrame="24.2518 12.6866 0.284177 1"/>
          <MiddleWire PositionInImageFrame="372.65 308.733 0 1" PositionInProbeFrame="34.0414 18.2214 0.00143166 1"/>
          <MiddleWire PositionInImageFrame="394.581 444.124 0 1" PositionInProbeFrame="44.1276 16.3483 0.207137 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.327472"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.251702"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.431466"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-0.558089 1.82053"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.99609 -1.31518"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-8.93875 2.39525"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="0.654296 -4.54292"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-3.31062 -0.466383"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-5.70205 2.7004"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-2.46369 -0.337507"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-5.39555 -0.853645"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-6.8447 -1.6463"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2576.42" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2576.421643"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="44" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="601.113 186.914 0"/>
          <Point WireName="8:L1_h1" Position="440.52 175.315 0"/>
          <Point WireName="9:M1_m1" Position="218.073 167.034 0"/>
          <Point WireName="4:G3_g3" Position="596.656 314.979 0"/>
          <Point WireName="5:H3_l3" Position="372.376 306.858 0"/>
          <Point WireName="6:M3_m3" Position="215.979 301.66 0"/>
          <Point WireName="1:H5_h5" Position="525.724 450.17 0"/>
          <Point WireName="2:L5_i5" Position="393.599 442.251 0"/>
          <Point WireName="3:M5_m5" Position="208.699 431.843 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="440.52 175.315 0 1" PositionInProbeFrame="24.0786 12.9257 0.326693 1"/>
          <MiddleWire PositionInImageFrame="372.376 306.858 0 1" PositionInProbeFrame="33.861 18.4402 0.218396 1"/>
          <MiddleWire PositionInImageFrame="393.599 442.251 0 1" PositionInProbeFrame="43.9506 16.6182 0.297318 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.128101"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.19455"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.372929"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="2.55632 2.83644"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.64582 -0.592302"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-6.99957 2.46727"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="3.64226 -3.35571"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.601501 0.081046"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-3.55023 2.83681"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.500911 0.830478"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-3.42854 -0.391181"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-5.28695 -1.23715"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2576.5" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2576.499543"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="45" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="599.957 184.406 0"/>
          <Point WireName="8:L1_h1" Position="439.176 173.041 0"/>
          <Point WireName="9:M1_m1" Position="218.14 165.284 0"/>
          <Point WireName="4:G3_g3" Position="595.301 312.165 0"/>
          <Point WireName="5:H3_l3" Position="373.264 304.648 0"/>
          <Point WireName="6:M3_m3" Position="216.056 299.968 0"/>
          <Point WireName="1:H5_h5" Position="524.896 447.866 0"/>
          <Point WireName="2:L5_i5" Position="392.726 440.125 0"/>
          <Point WireName="3:M5_m5" Position="208.53 430.249 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="439.176 173.041 0 1" PositionInProbeFrame="23.9208 12.981 0.331438 1"/>
          <MiddleWire PositionInImageFrame="373.264 304.648 0 1" PositionInProbeFrame="33.7066 18.3283 0.319911 1"/>
          <MiddleWire PositionInImageFrame="392.726 440.125 0 1" PositionInProbeFrame="43.7949 16.6464 0.237159 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.177999"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.300094"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.342636"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="1.404 2.40469"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-2.32719 -0.743986"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-6.9257 2.82218"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="2.29473 -4.08585"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.74366 -0.067709"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-3.46283 3.25739"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-0.315572 0.621991"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-3.68786 -0.38104"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-5.44269 -0.71128"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2576.58" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2576.578071"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="46" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="600.663 182.367 0"/>
          <Point WireName="8:L1_h1" Position="437.844 170.793 0"/>
          <Point WireName="9:M1_m1" Position="217.793 162.826 0"/>
          <Point WireName="4:G3_g3" Position="595.607 310.21 0"/>
          <Point WireName="5:H3_l3" Position="375.862 302.46 0"/>
          <Point WireName="6:M3_m3" Position="215.166 298.085 0"/>
          <Point WireName="1:H5_h5" Position="525.887 445.803 0"/>
          <Point WireName="2:L5_i5" Position="390.861 437.981 0"/>
          <Point WireName="3:M5_m5" Position="207.984 427.803 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="437.844 170.793 0 1" PositionInProbeFrame="23.4788 13.0229 0.289419 1"/>
          <MiddleWire PositionInImageFrame="375.862 302.46 0 1" PositionInProbeFrame="33.2918 17.9695 0.501653 1"/>
          <MiddleWire PositionInImageFrame="390.861 437.981 0 1" PositionInProbeFrame="43.358 16.659 0.411644 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.315889"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.576556"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.62434"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="1.01364 6.88087"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-2.87475 2.98106"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-8.25951 5.3796"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="1.05473 0.452264"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.0177266 3.26316"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-5.78939 6.36731"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-1.30239 4.7807"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-6.11679 3.24654"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-7.87536 1.81349"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2576.66" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2576.655900"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="47" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="600.058 180.316 0"/>
          <Point WireName="8:L1_h1" Position="435.794 168.791 0"/>
          <Point WireName="9:M1_m1" Position="218.076 161.56 0"/>
          <Point WireName="4:G3_g3" Position="595.322 307.765 0"/>
          <Point WireName="5:H3_l3" Position="376.199 300.782 0"/>
          <Point WireName="6:M3_m3" Position="215.373 296.903 0"/>
          <Point WireName="1:H5_h5" Position="524.587 443.5 0"/>
          <Point WireName="2:L5_i5" Position="388.485 435.98 0"/>
          <Point WireName="3:M5_m5" Position="208.538 425.853 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="435.794 168.791 0 1" PositionInProbeFrame="23.546 13.1512 0.0791956 1"/>
          <MiddleWire PositionInImageFrame="376.199 300.782 0 1" PositionInProbeFrame="33.3629 17.9534 0.0504713 1"/>
          <MiddleWire PositionInImageFrame="388.485 435.98 0 1" PositionInProbeFrame="43.4149 16.8272 0.28294 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.312375"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.237164"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.491161"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="0.139193 3.58265"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-2.14054 0.229424"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-8.23233 3.67288"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="0.753196 -3.2185"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-2.86886 0.668644"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-5.58634 4.7652"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-2.36409 1.4062"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-5.85542 0.575813"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-7.07128 -0.535306"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2576.73" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2576.734429"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="48" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="600.494 178.751 0"/>
          <Point WireName="8:L1_h1" Position="432.664 168.819 0"/>
          <Point WireName="9:M1_m1" Position="218.421 161.825 0"/>
          <Point WireName="4:G3_g3" Position="595.659 306.661 0"/>
          <Point WireName="5:H3_l3" Position="377.42 300.842 0"/>
          <Point WireName="6:M3_m3" Position="215.53 296.811 0"/>
          <Point WireName="1:H5_h5" Position="525.17 442.631 0"/>
          <Point WireName="2:L5_i5" Position="386.386 435.899 0"/>
          <Point WireName="3:M5_m5" Position="209.97 425.578 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="432.664 168.819 0 1" PositionInProbeFrame="23.3097 13.4081 0.387802 1"/>
          <MiddleWire PositionInImageFrame="377.42 300.842 0 1" PositionInProbeFrame="33.1601 17.8514 -0.0541659 1"/>
          <MiddleWire PositionInImageFrame="386.386 435.899 0 1" PositionInProbeFrame="43.185 17.0101 0.64723 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.379199"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.362979"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.827294"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="0.498313 5.27185"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.86432 3.24414"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.94588 6.41244"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="0.758178 -1.07235"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-3.6549 3.44931"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-5.74282 7.14511"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-2.36599 3.65588"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-7.23827 3.3993"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-6.20821 1.65829"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2576.81" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2576.812214"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="49" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="600.497 177.828 0"/>
          <Point WireName="8:L1_h1" Position="432.175 167.503 0"/>
          <Point WireName="9:M1_m1" Position="217.509 159.842 0"/>
          <Point WireName="4:G3_g3" Position="595.869 305.974 0"/>
          <Point WireName="5:H3_l3" Position="378.375 299.564 0"/>
          <Point WireName="6:M3_m3" Position="214.693 295.851 0"/>
          <Point WireName="1:H5_h5" Position="525.31 441.942 0"/>
          <Point WireName="2:L5_i5" Position="384.769 434.586 0"/>
          <Point WireName="3:M5_m5" Position="207.97 424.808 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="432.175 167.503 0 1" PositionInProbeFrame="23.745 13.6914 0.506782 1"/>
          <MiddleWire PositionInImageFrame="378.375 299.564 0 1" PositionInProbeFrame="33.5771 18.056 0.238415 1"/>
          <MiddleWire PositionInImageFrame="384.769 434.586 0 1" PositionInProbeFrame="43.5988 17.4294 0.912471 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.381565"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.3215"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.989732"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="4.03579 -2.25112"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.58223 -3.98255"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.45636 -0.509534"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="4.99484 -8.33144"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.87088 -3.41911"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-2.68486 1.27286"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="2.27266 -3.30256"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-4.86567 -3.61182"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-3.82009 -3.99716"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2576.89" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2576.890729"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="50" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="599.344 177.647 0"/>
          <Point WireName="8:L1_h1" Position="429.793 166.505 0"/>
          <Point WireName="9:M1_m1" Position="216.913 158.757 0"/>
          <Point WireName="4:G3_g3" Position="594.248 306.087 0"/>
          <Point WireName="5:H3_l3" Position="379.348 298.993 0"/>
          <Point WireName="6:M3_m3" Position="214.309 295.415 0"/>
          <Point WireName="1:H5_h5" Position="524.152 441.588 0"/>
          <Point WireName="2:L5_i5" Position="383.503 434.031 0"/>
          <Point WireName="3:M5_m5" Position="207.249 424.39 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="429.793 166.505 0 1" PositionInProbeFrame="23.4393 13.8465 0.1107 1"/>
          <MiddleWire PositionInImageFrame="379.348 298.993 0 1" PositionInProbeFrame="33.291 17.9203 -0.118941 1"/>
          <MiddleWire PositionInImageFrame="383.503 434.031 0 1" PositionInProbeFrame="43.3108 17.4472 0.31146 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.15285"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.169614"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.39008"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="3.2062 2.16983"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="0.259022 -0.60192"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.68634 2.04716"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="3.39233 -3.62476"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.27365 -0.155779"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-3.00814 4.47131"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.835746 0.770817"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-3.315 0.0719167"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-4.78601 -0.78798"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2576.97" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2576.968529"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="51" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="598.648 177.715 0"/>
          <Point WireName="8:L1_h1" Position="426.367 166.724 0"/>
          <Point WireName="9:M1_m1" Position="215.68 159.655 0"/>
          <Point WireName="4:G3_g3" Position="593.441 306.247 0"/>
          <Point WireName="5:H3_l3" Position="378.737 299.591 0"/>
          <Point WireName="6:M3_m3" Position="213.15 296.264 0"/>
          <Point WireName="1:H5_h5" Position="523.229 441.656 0"/>
          <Point WireName="2:L5_i5" Position="381.862 434.533 0"/>
          <Point WireName="3:M5_m5" Position="206.078 425.357 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="426.367 166.724 0 1" PositionInProbeFrame="23.4481 14.0427 0.455899 1"/>
          <MiddleWire PositionInImageFrame="378.737 299.591 0 1" PositionInProbeFrame="33.3146 17.9061 -0.0942511 1"/>
          <MiddleWire PositionInImageFrame="381.862 434.533 0 1" PositionInProbeFrame="43.3295 17.5169 0.40756 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.250172"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.161346"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.506869"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="2.62466 1.77613"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-2.74624 -0.707568"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-6.78793 2.75644"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="2.79456 -3.92415"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.90127 0.124225"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-3.94172 5.13289"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.218655 0.42577"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-4.49913 0.267303"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-5.6366 -0.00714319"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2577.05" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2577.046686"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="52" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="597.858 178.845 0"/>
          <Point WireName="8:L1_h1" Position="425.52 168.169 0"/>
          <Point WireName="9:M1_m1" Position="214.548 160.884 0"/>
          <Point WireName="4:G3_g3" Position="593.15 307.44 0"/>
          <Point WireName="5:H3_l3" Position="379.579 301.419 0"/>
          <Point WireName="6:M3_m3" Position="211.86 297.868 0"/>
          <Point WireName="1:H5_h5" Position="522.648 442.934 0"/>
          <Point WireName="2:L5_i5" Position="381.404 436.197 0"/>
          <Point WireName="3:M5_m5" Position="204.003 427.286 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="425.52 168.169 0 1" PositionInProbeFrame="23.7471 13.9919 0.351925 1"/>
          <MiddleWire PositionInImageFrame="379.579 301.419 0 1" PositionInProbeFrame="33.6095 17.7271 0.0644463 1"/>
          <MiddleWire PositionInImageFrame="381.404 436.197 0 1" PositionInProbeFrame="43.6326 17.4258 0.11331 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.353574"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.239419"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.39784"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="1.28886 -1.16102"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.63398 -3.21525"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-8.47524 0.117013"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="2.00748 -6.78635"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-2.22679 -2.02491"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-5.73684 2.88118"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-0.810582 -2.30514"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-4.83508 -1.97494"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-8.16773 -1.92003"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2577.13" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2577.125129"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="53" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="596.482 180.595 0"/>
          <Point WireName="8:L1_h1" Position="422.815 170.005 0"/>
          <Point WireName="9:M1_m1" Position="212.963 163.715 0"/>
          <Point WireName="4:G3_g3" Position="592.039 309.361 0"/>
          <Point WireName="5:H3_l3" Position="378.618 303.48 0"/>
          <Point WireName="6:M3_m3" Position="209.013 299.707 0"/>
          <Point WireName="1:H5_h5" Position="520.626 444.618 0"/>
          <Point WireName="2:L5_i5" Position="378.716 438.034 0"/>
          <Point WireName="3:M5_m5" Position="201.438 429.263 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="422.815 170.005 0 1" PositionInProbeFrame="23.555 14.3201 0.555978 1"/>
          <MiddleWire PositionInImageFrame="378.618 303.48 0 1" PositionInProbeFrame="33.4291 17.8611 0.248935 1"/>
          <MiddleWire PositionInImageFrame="378.716 438.034 0 1" PositionInProbeFrame="43.4489 17.6754 0.233983 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.361875"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.304123"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.459204"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="2.86011 3.1909"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.4853 1.09214"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.17854 5.2647"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="3.74486 -2.27654"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.293097 2.46854"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-5.79969 7.02313"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-0.0923662 1.9055"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-4.96695 2.27645"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-8.04623 2.34521"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2577.2" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2577.203414"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="54" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="593.909 183.369 0"/>
          <Point WireName="8:L1_h1" Position="417.934 174.089 0"/>
          <Point WireName="9:M1_m1" Position="211.612 166.637 0"/>
          <Point WireName="4:G3_g3" Position="590.151 312.033 0"/>
          <Point WireName="5:H3_l3" Position="378.102 306.094 0"/>
          <Point WireName="6:M3_m3" Position="207.251 301.955 0"/>
          <Point WireName="1:H5_h5" Position="518.116 447.142 0"/>
          <Point WireName="2:L5_i5" Position="376.769 440.427 0"/>
          <Point WireName="3:M5_m5" Position="200.956 431.757 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="417.934 174.089 0 1" PositionInProbeFrame="23.9892 14.7349 0.636403 1"/>
          <MiddleWire PositionInImageFrame="378.102 306.094 0 1" PositionInProbeFrame="33.8692 17.9992 0.0843524 1"/>
          <MiddleWire PositionInImageFrame="376.769 440.427 0 1" PositionInProbeFrame="43.8871 17.9846 -0.0680605 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.430522"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.0807374"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.163485"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="2.79026 -0.72245"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.74638 -0.685368"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-6.08405 3.07905"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="4.84686 -6.26218"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.122892 -0.814212"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-4.63133 4.19308"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.863285 -1.93445"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-1.79728 -1.02342"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-5.1119 -0.208335"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2577.28" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2577.281014"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="55" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="591.611 186.101 0"/>
          <Point WireName="8:L1_h1" Position="415.131 177.237 0"/>
          <Point WireName="9:M1_m1" Position="209.631 169.486 0"/>
          <Point WireName="4:G3_g3" Position="588.216 315.189 0"/>
          <Point WireName="5:H3_l3" Position="377.324 308.809 0"/>
          <Point WireName="6:M3_m3" Position="206.014 304.582 0"/>
          <Point WireName="1:H5_h5" Position="515.999 449.893 0"/>
          <Point WireName="2:L5_i5" Position="374.287 443.24 0"/>
          <Point WireName="3:M5_m5" Position="199.432 434.635 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="415.131 177.237 0 1" PositionInProbeFrame="24.4151 14.794 -0.0425497 1"/>
          <MiddleWire PositionInImageFrame="377.324 308.809 0 1" PositionInProbeFrame="34.2997 17.9458 -0.591685 1"/>
          <MiddleWire PositionInImageFrame="374.287 443.24 0 1" PositionInProbeFrame="44.3119 18.0367 -0.754311 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.433553"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.708505"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.793816"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="0.405507 -3.45154"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.88982 -2.81866"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-8.0987 0.294804"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="2.76996 -8.55947"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-6.04818 -3.92179"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-5.9559 1.1956"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-1.44052 -4.65668"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-0.700995 -3.54384"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-6.77796 -2.94715"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2577.36" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2577.359700"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="56" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="590.209 189.215 0"/>
          <Point WireName="8:L1_h1" Position="411.758 179.916 0"/>
          <Point WireName="9:M1_m1" Position="207.608 172.414 0"/>
          <Point WireName="4:G3_g3" Position="586.422 318.253 0"/>
          <Point WireName="5:H3_l3" Position="376.296 311.915 0"/>
          <Point WireName="6:M3_m3" Position="204.122 307.501 0"/>
          <Point WireName="1:H5_h5" Position="513.998 453.308 0"/>
          <Point WireName="2:L5_i5" Position="370.777 446.294 0"/>
          <Point WireName="3:M5_m5" Position="196.923 437.482 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="411.758 179.916 0 1" PositionInProbeFrame="24.2267 15.2699 0.486221 1"/>
          <MiddleWire PositionInImageFrame="376.296 311.915 0 1" PositionInProbeFrame="34.1246 18.2243 -0.197193 1"/>
          <MiddleWire PositionInImageFrame="370.777 446.294 0 1" PositionInProbeFrame="44.1263 18.4765 -0.198826 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.335602"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.264146"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.216401"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="3.44451 1.99122"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-2.46844 2.09098"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.73661 5.53121"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="5.40567 -3.1749"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.934754 1.58853"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-3.47406 6.41514"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.967382 1.06676"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-1.15268 1.73975"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-4.92444 2.19216"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2577.44" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2577.437443"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="57" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="588.648 192.646 0"/>
          <Point WireName="8:L1_h1" Position="410.226 182.727 0"/>
          <Point WireName="9:M1_m1" Position="206.071 175.953 0"/>
          <Point WireName="4:G3_g3" Position="585.055 321.44 0"/>
          <Point WireName="5:H3_l3" Position="375.665 314.917 0"/>
          <Point WireName="6:M3_m3" Position="202.086 311.031 0"/>
          <Point WireName="1:H5_h5" Position="512.52 456.379 0"/>
          <Point WireName="2:L5_i5" Position="369.223 449.243 0"/>
          <Point WireName="3:M5_m5" Position="194.901 440.915 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="410.226 182.727 0 1" PositionInProbeFrame="24.4946 15.3772 0.392078 1"/>
          <MiddleWire PositionInImageFrame="375.665 314.917 0 1" PositionInProbeFrame="34.3915 18.2434 -0.130172 1"/>
          <MiddleWire PositionInImageFrame="369.223 449.243 0 1" PositionInProbeFrame="44.3946 18.5759 -0.335126 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.237581"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.178168"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.302917"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="3.19239 1.79406"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-2.14717 1.36969"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.99561 5.58455"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="5.38328 -3.61361"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.854298 1.00892"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-4.19664 6.46184"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.864826 0.538704"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-0.89099 1.16746"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-5.59708 2.14493"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2577.52" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2577.515814"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="58" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="587.722 196.401 0"/>
          <Point WireName="8:L1_h1" Position="409.797 185.775 0"/>
          <Point WireName="9:M1_m1" Position="204.842 179.64 0"/>
          <Point WireName="4:G3_g3" Position="584.014 325.325 0"/>
          <Point WireName="5:H3_l3" Position="376.228 318.399 0"/>
          <Point WireName="6:M3_m3" Position="200.359 315.139 0"/>
          <Point WireName="1:H5_h5" Position="512.033 459.826 0"/>
          <Point WireName="2:L5_i5" Position="369.037 452.538 0"/>
          <Point WireName="3:M5_m5" Position="193.226 444.479 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="409.797 185.775 0 1" PositionInProbeFrame="24.9498 15.3023 0.332897 1"/>
          <MiddleWire PositionInImageFrame="376.228 318.399 0 1" PositionInProbeFrame="34.8365 18.0746 0.202777 1"/>
          <MiddleWire PositionInImageFrame="369.037 452.538 0 1" PositionInProbeFrame="44.8455 18.5246 -0.485517 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.262897"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.232289"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.470832"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="1.92494 -0.901014"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.17573 -1.66615"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.60298 3.64189"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="4.25179 -6.16185"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.188177 -1.48413"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-6.0517 4.95663"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.53017 -2.29409"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-1.06834 -1.51387"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-7.15043 0.112185"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2577.59" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2577.593471"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="59" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="586.455 199.895 0"/>
          <Point WireName="8:L1_h1" Position="407.908 188.783 0"/>
          <Point WireName="9:M1_m1" Position="205.642 180.835 0"/>
          <Point WireName="4:G3_g3" Position="582.333 329.137 0"/>
          <Point WireName="5:H3_l3" Position="376.768 321.501 0"/>
          <Point WireName="6:M3_m3" Position="200.702 316.559 0"/>
          <Point WireName="1:H5_h5" Position="510.42 463.31 0"/>
          <Point WireName="2:L5_i5" Position="366.998 455.331 0"/>
          <Point WireName="3:M5_m5" Position="193.653 445.471 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="407.908 188.783 0 1" PositionInProbeFrame="24.957 15.5045 0.410057 1"/>
          <MiddleWire PositionInImageFrame="376.768 321.501 0 1" PositionInProbeFrame="34.8596 18.0491 0.208738 1"/>
          <MiddleWire PositionInImageFrame="366.998 455.331 0 1" PositionInProbeFrame="44.8584 18.6729 -0.377587 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.280269"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.224207"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.374798"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="1.65537 2.72168"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.02946 1.21171"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.78466 4.28222"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="3.35376 -2.23343"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.0703931 1.30305"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-4.90347 5.80935"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-0.509146 1.18006"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-1.74559 1.05402"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-6.13112 0.525499"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2577.67" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2577.671700"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="60" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="587.439 199.797 0"/>
          <Point WireName="8:L1_h1" Position="405.001 189.043 0"/>
          <Point WireName="9:M1_m1" Position="203.747 181.475 0"/>
          <Point WireName="4:G3_g3" Position="583.16 328.976 0"/>
          <Point WireName="5:H3_l3" Position="377.233 321.907 0"/>
          <Point WireName="6:M3_m3" Position="198.568 317.507 0"/>
          <Point WireName="1:H5_h5" Position="510.279 463.128 0"/>
          <Point WireName="2:L5_i5" Position="363.724 455.821 0"/>
          <Point WireName="3:M5_m5" Position="191.523 446.294 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="405.001 189.043 0 1" PositionInProbeFrame="25.0963 15.862 0.505186 1"/>
          <MiddleWire PositionInImageFrame="377.233 321.907 0 1" PositionInProbeFrame="35.0135 18.1308 0.0882719 1"/>
          <MiddleWire PositionInImageFrame="363.724 455.821 0 1" PositionInProbeFrame="44.9922 19.0336 -0.228515 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.321202"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.0730188"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.190905"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="4.67442 0.327519"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-2.10547 -0.437361"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.69194 3.23641"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="6.39635 -4.67665"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.784206 -0.354163"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-4.8698 5.08402"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="1.73725 -1.17082"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-1.21802 -0.311492"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-5.91368 -0.312127"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2577.75" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2577.749757"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="61" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="586.315 201.053 0"/>
          <Point WireName="8:L1_h1" Position="403.746 190.392 0"/>
          <Point WireName="9:M1_m1" Position="201.696 182.964 0"/>
          <Point WireName="4:G3_g3" Position="581.753 330.136 0"/>
          <Point WireName="5:H3_l3" Position="378.776 322.797 0"/>
          <Point WireName="6:M3_m3" Position="197.256 318.861 0"/>
          <Point WireName="1:H5_h5" Position="509.593 464.224 0"/>
          <Point WireName="2:L5_i5" Position="361.391 456.77 0"/>
          <Point WireName="3:M5_m5" Position="190.148 447.707 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="403.746 190.392 0 1" PositionInProbeFrame="25.3636 15.8326 0.0724505 1"/>
          <MiddleWire PositionInImageFrame="378.776 322.797 0 1" PositionInProbeFrame="35.2777 17.9 0.122796 1"/>
          <MiddleWire PositionInImageFrame="361.391 456.77 0 1" PositionInProbeFrame="45.2422 19.1435 -0.387233 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.259232"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.255716"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.409644"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="3.39328 -2.01995"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.1843 -2.40546"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.89463 1.44434"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="4.92248 -7.10198"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.331678 -3.02607"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-6.24289 3.17656"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="1.07601 -3.58745"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-1.51064 -2.63449"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-7.25886 -2.14324"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2577.83" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2577.828243"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="62" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="583.654 203.309 0"/>
          <Point WireName="8:L1_h1" Position="400.467 191.274 0"/>
          <Point WireName="9:M1_m1" Position="200.28 183.99 0"/>
          <Point WireName="4:G3_g3" Position="579.635 331.425 0"/>
          <Point WireName="5:H3_l3" Position="378.901 324.914 0"/>
          <Point WireName="6:M3_m3" Position="196.168 320.19 0"/>
          <Point WireName="1:H5_h5" Position="507.338 466.527 0"/>
          <Point WireName="2:L5_i5" Position="357.267 458.108 0"/>
          <Point WireName="3:M5_m5" Position="189.788 449.049 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="400.467 191.274 0 1" PositionInProbeFrame="25.4089 16.2981 0.117737 1"/>
          <MiddleWire PositionInImageFrame="378.901 324.914 0 1" PositionInProbeFrame="35.3308 18.1422 0.227898 1"/>
          <MiddleWire PositionInImageFrame="357.267 458.108 0 1" PositionInProbeFrame="45.2707 19.7425 0.0273593 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.179516"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.292461"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.202486"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="5.3551 -0.646651"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="1.00628 -2.12559"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-4.77024 2.06488"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="7.55763 -6.6865"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="3.52604 -1.58847"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-2.66078 4.10797"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="3.68944 -2.0698"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-0.0609642 -1.85232"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-2.82028 -1.18935"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2577.91" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2577.905843"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="63" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="581.866 205.217 0"/>
          <Point WireName="8:L1_h1" Position="395.069 192.799 0"/>
          <Point WireName="9:M1_m1" Position="198.736 185.485 0"/>
          <Point WireName="4:G3_g3" Position="577.844 333.361 0"/>
          <Point WireName="5:H3_l3" Position="378.567 326.644 0"/>
          <Point WireName="6:M3_m3" Position="194.719 321.673 0"/>
          <Point WireName="1:H5_h5" Position="505.499 468.718 0"/>
          <Point WireName="2:L5_i5" Position="354.894 459.733 0"/>
          <Point WireName="3:M5_m5" Position="189.091 450.485 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="395.069 192.799 0 1" PositionInProbeFrame="25.5543 16.4865 0.415193 1"/>
          <MiddleWire PositionInImageFrame="378.567 326.644 0 1" PositionInProbeFrame="35.5016 17.9503 0.130182 1"/>
          <MiddleWire PositionInImageFrame="354.894 459.733 0 1" PositionInProbeFrame="45.4307 19.7418 -0.0469739 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.368056"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.197953"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.23537"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="2.34496 -1.09835"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.85295 -2.72393"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.56718 1.47286"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="4.62085 -7.10401"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.151003 -2.17949"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-5.28612 3.51119"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.777159 -2.17881"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-2.1201 -2.33676"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-4.6156 -1.82548"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2577.99" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2577.985271"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="64" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="581.275 206.66 0"/>
          <Point WireName="8:L1_h1" Position="394.512 194.949 0"/>
          <Point WireName="9:M1_m1" Position="197.661 187.572 0"/>
          <Point WireName="4:G3_g3" Position="577.23 334.807 0"/>
          <Point WireName="5:H3_l3" Position="378.94 328.515 0"/>
          <Point WireName="6:M3_m3" Position="193.043 322.955 0"/>
          <Point WireName="1:H5_h5" Position="505.482 470.104 0"/>
          <Point WireName="2:L5_i5" Position="353.572 461.666 0"/>
          <Point WireName="3:M5_m5" Position="186.391 452 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="394.512 194.949 0 1" PositionInProbeFrame="25.6737 16.451 0.238821 1"/>
          <MiddleWire PositionInImageFrame="378.94 328.515 0 1" PositionInProbeFrame="35.6207 17.8112 0.235714 1"/>
          <MiddleWire PositionInImageFrame="353.572 461.666 0 1" PositionInProbeFrame="45.5485 19.7243 -0.188868 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.318304"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.296119"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.309006"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="1.57357 -1.15536"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.80056 -2.07124"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-8.81487 1.96924"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="3.79716 -7.15629"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.535769 -1.90523"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-7.16497 3.2037"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.520774 -2.30633"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-3.02867 -1.91513"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-7.54905 -1.90058"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2578.06" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2578.062957"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="65" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="580.856 207.491 0"/>
          <Point WireName="8:L1_h1" Position="393.59 194.956 0"/>
          <Point WireName="9:M1_m1" Position="198.453 187.607 0"/>
          <Point WireName="4:G3_g3" Position="576.867 335.449 0"/>
          <Point WireName="5:H3_l3" Position="380.679 327.999 0"/>
          <Point WireName="6:M3_m3" Position="193.256 322.967 0"/>
          <Point WireName="1:H5_h5" Position="505.624 470.218 0"/>
          <Point WireName="2:L5_i5" Position="354.032 461.344 0"/>
          <Point WireName="3:M5_m5" Position="186.201 452.191 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="393.59 194.956 0 1" PositionInProbeFrame="25.4229 16.5079 0.122764 1"/>
          <MiddleWire PositionInImageFrame="380.679 327.999 0 1" PositionInProbeFrame="35.3805 17.6297 0.214235 1"/>
          <MiddleWire PositionInImageFrame="354.032 461.344 0 1" PositionInProbeFrame="45.3118 19.6403 -0.583734 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.30742"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.274104"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.558778"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="0.736429 3.2199"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.31624 1.38034"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-8.42296 5.12456"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="2.88301 -2.97749"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.24163 0.784984"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-7.48504 6.32925"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-0.0185489 1.26797"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-1.83722 1.13804"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-8.40487 1.39822"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2578.14" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2578.141371"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="66" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="581.029 208.241 0"/>
          <Point WireName="8:L1_h1" Position="391.273 196.499 0"/>
          <Point WireName="9:M1_m1" Position="199.657 187.563 0"/>
          <Point WireName="4:G3_g3" Position="576.91 336.546 0"/>
          <Point WireName="5:H3_l3" Position="382.771 329.04 0"/>
          <Point WireName="6:M3_m3" Position="194.086 323.468 0"/>
          <Point WireName="1:H5_h5" Position="504.956 470.303 0"/>
          <Point WireName="2:L5_i5" Position="349.773 461.823 0"/>
          <Point WireName="3:M5_m5" Position="186.742 452.853 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="391.273 196.499 0 1" PositionInProbeFrame="25.5153 16.8388 0.164693 1"/>
          <MiddleWire PositionInImageFrame="382.771 329.04 0 1" PositionInProbeFrame="35.4932 17.6087 0.0288287 1"/>
          <MiddleWire PositionInImageFrame="349.773 461.823 0 1" PositionInProbeFrame="45.3902 20.0702 -0.181257 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.190748"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.0513394"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.232543"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="2.20102 2.48151"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.81275 1.68095"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.95554 3.78769"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="4.26253 -3.3567"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.606848 0.286111"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-5.34593 5.54962"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.69111 -0.0786696"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-2.58281 0.389945"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-6.50938 0.79112"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2578.22" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2578.218986"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="67" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="581.51 208.891 0"/>
          <Point WireName="8:L1_h1" Position="390.338 198.518 0"/>
          <Point WireName="9:M1_m1" Position="201.545 190.277 0"/>
          <Point WireName="4:G3_g3" Position="577.288 337.732 0"/>
          <Point WireName="5:H3_l3" Position="385.379 331.141 0"/>
          <Point WireName="6:M3_m3" Position="197.281 326.376 0"/>
          <Point WireName="1:H5_h5" Position="505.263 471.764 0"/>
          <Point WireName="2:L5_i5" Position="348.441 463.733 0"/>
          <Point WireName="3:M5_m5" Position="190.577 455.692 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="390.338 198.518 0 1" PositionInProbeFrame="25.4648 16.738 0.486972 1"/>
          <MiddleWire PositionInImageFrame="385.379 331.141 0 1" PositionInProbeFrame="35.4576 17.2669 0.141981 1"/>
          <MiddleWire PositionInImageFrame="348.441 463.733 0 1" PositionInProbeFrame="45.334 20.0365 0.517702 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.567191"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.297421"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.785608"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-0.595598 3.93638"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-5.91271 4.19286"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.30189 6.66997"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="1.1684 -1.3753"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.57575 2.85207"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-5.58061 8.61656"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-2.66228 2.0621"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-7.45143 2.72583"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-6.2991 3.77989"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2578.3" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2578.297157"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="68" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="584.661 210.64 0"/>
          <Point WireName="8:L1_h1" Position="389.561 200.663 0"/>
          <Point WireName="9:M1_m1" Position="201.956 192.724 0"/>
          <Point WireName="4:G3_g3" Position="580.85 340.164 0"/>
          <Point WireName="5:H3_l3" Position="389.846 334.091 0"/>
          <Point WireName="6:M3_m3" Position="199.171 327.88 0"/>
          <Point WireName="1:H5_h5" Position="509.621 474.527 0"/>
          <Point WireName="2:L5_i5" Position="349.602 465.749 0"/>
          <Point WireName="3:M5_m5" Position="191.456 457.284 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="389.561 200.663 0 1" PositionInProbeFrame="25.7043 16.8284 0.237347 1"/>
          <MiddleWire PositionInImageFrame="389.846 334.091 0 1" PositionInProbeFrame="35.7136 16.9872 -0.264529 1"/>
          <MiddleWire PositionInImageFrame="349.602 465.749 0 1" PositionInProbeFrame="45.5888 19.9796 0.105107 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.392194"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.364999"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.42807"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="1.14867 3.03933"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-4.09742 3.26961"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-8.25223 5.1946"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="2.91125 -1.60009"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-3.23962 2.26609"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-5.46372 6.18677"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-0.526715 1.94446"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-5.1633 1.52137"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-7.60493 1.42768"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2578.37" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2578.374943"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="69" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="584.752 211.359 0"/>
          <Point WireName="8:L1_h1" Position="386.909 200.05 0"/>
          <Point WireName="9:M1_m1" Position="200.3 193.477 0"/>
          <Point WireName="4:G3_g3" Position="581.112 340.853 0"/>
          <Point WireName="5:H3_l3" Position="390.538 334.229 0"/>
          <Point WireName="6:M3_m3" Position="197.009 328.411 0"/>
          <Point WireName="1:H5_h5" Position="508.893 474.842 0"/>
          <Point WireName="2:L5_i5" Position="346.42 465.289 0"/>
          <Point WireName="3:M5_m5" Position="189.754 457.821 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="386.909 200.05 0 1" PositionInProbeFrame="25.6616 17.1397 0.257156 1"/>
          <MiddleWire PositionInImageFrame="390.538 334.229 0 1" PositionInProbeFrame="35.6837 17.0322 -0.294536 1"/>
          <MiddleWire PositionInImageFrame="346.42 465.289 0 1" PositionInProbeFrame="45.5409 20.3195 0.232495 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.332595"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.398417"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.469989"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="3.27781 4.01126"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.0366 3.24367"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.92295 6.67137"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="5.34815 -0.64985"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-2.16048 2.801"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-5.50352 7.45031"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="1.04812 2.60784"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-4.7295 1.67864"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-7.04805 2.70554"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2578.45" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2578.453171"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="70" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="583.656 213.503 0"/>
          <Point WireName="8:L1_h1" Position="386.739 201.792 0"/>
          <Point WireName="9:M1_m1" Position="201.156 195.609 0"/>
          <Point WireName="4:G3_g3" Position="579.67 342.314 0"/>
          <Point WireName="5:H3_l3" Position="392.976 335.714 0"/>
          <Point WireName="6:M3_m3" Position="198.354 330.579 0"/>
          <Point WireName="1:H5_h5" Position="508.358 476.061 0"/>
          <Point WireName="2:L5_i5" Position="346.993 466.642 0"/>
          <Point WireName="3:M5_m5" Position="190.777 459.947 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="386.739 201.792 0 1" PositionInProbeFrame="25.9839 17.2619 -0.161507 1"/>
          <MiddleWire PositionInImageFrame="392.976 335.714 0 1" PositionInProbeFrame="36.0108 16.9604 -0.360394 1"/>
          <MiddleWire PositionInImageFrame="346.993 466.642 0 1" PositionInProbeFrame="45.8614 20.4349 -0.303213 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.318809"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.424409"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.198274"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="3.57061 1.63138"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="0.804425 0.864837"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.6907 4.777"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="5.44315 -3.69927"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.02782 -0.139096"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-2.63408 5.60574"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="2.19572 -0.586108"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-0.325449 -1.05095"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-4.35293 0.833752"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2578.53" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2578.530814"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="71" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="583.694 216.069 0"/>
          <Point WireName="8:L1_h1" Position="384.991 202.741 0"/>
          <Point WireName="9:M1_m1" Position="201.135 194.318 0"/>
          <Point WireName="4:G3_g3" Position="579.235 344.708 0"/>
          <Point WireName="5:H3_l3" Position="394.21 337.038 0"/>
          <Point WireName="6:M3_m3" Position="198.088 329.714 0"/>
          <Point WireName="1:H5_h5" Position="507.59 478.284 0"/>
          <Point WireName="2:L5_i5" Position="345.863 467.323 0"/>
          <Point WireName="3:M5_m5" Position="191.104 459.174 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="384.991 202.741 0 1" PositionInProbeFrame="26.0746 17.4451 0.257329 1"/>
          <MiddleWire PositionInImageFrame="394.21 337.038 0 1" PositionInProbeFrame="36.1135 16.879 0.0285401 1"/>
          <MiddleWire PositionInImageFrame="345.863 467.323 0 1" PositionInProbeFrame="45.9561 20.5514 0.015231 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.131137"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.14441"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.212923"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="4.24025 2.87019"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.21955 0.412586"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.10646 2.11348"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="5.61634 -2.63058"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.68911 -0.113299"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-2.31811 3.36889"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="2.00808 0.30475"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-1.46167 -1.75443"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-3.46795 -1.3102"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2578.61" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2578.609643"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="72" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="582.808 214.743 0"/>
          <Point WireName="8:L1_h1" Position="378.672 201.861 0"/>
          <Point WireName="9:M1_m1" Position="198.79 194.576 0"/>
          <Point WireName="4:G3_g3" Position="578.399 343.25 0"/>
          <Point WireName="5:H3_l3" Position="393.897 336.569 0"/>
          <Point WireName="6:M3_m3" Position="195.657 328.633 0"/>
          <Point WireName="1:H5_h5" Position="506.417 477.526 0"/>
          <Point WireName="2:L5_i5" Position="339.063 467.114 0"/>
          <Point WireName="3:M5_m5" Position="187.758 457.992 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="378.672 201.861 0 1" PositionInProbeFrame="26.1458 17.8245 0.418798 1"/>
          <MiddleWire PositionInImageFrame="393.897 336.569 0 1" PositionInProbeFrame="36.2112 16.805 -0.346588 1"/>
          <MiddleWire PositionInImageFrame="339.063 467.114 0 1" PositionInProbeFrame="46.0227 20.936 0.358635 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.351159"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.41968"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.598003"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="3.55791 0.104231"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.84539 -1.46741"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.25825 1.39314"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="5.12538 -5.51731"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.94925 -1.99833"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-4.41466 1.32056"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="1.31977 -1.79492"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-5.06769 -2.95292"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-6.33767 -3.44967"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2578.69" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2578.687629"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="73" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="581.532 213.187 0"/>
          <Point WireName="8:L1_h1" Position="373.087 198.504 0"/>
          <Point WireName="9:M1_m1" Position="197.036 191.793 0"/>
          <Point WireName="4:G3_g3" Position="577.378 341.264 0"/>
          <Point WireName="5:H3_l3" Position="396.201 334.468 0"/>
          <Point WireName="6:M3_m3" Position="192.412 327 0"/>
          <Point WireName="1:H5_h5" Position="504.902 475.825 0"/>
          <Point WireName="2:L5_i5" Position="336.724 464.935 0"/>
          <Point WireName="3:M5_m5" Position="185.534 455.814 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="373.087 198.504 0 1" PositionInProbeFrame="25.8454 18.2787 0.539563 1"/>
          <MiddleWire PositionInImageFrame="396.201 334.468 0 1" PositionInProbeFrame="35.9395 16.5913 -0.207652 1"/>
          <MiddleWire PositionInImageFrame="336.724 464.935 0 1" PositionInProbeFrame="45.7404 21.0983 -0.0987011 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.452945"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.261503"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.266732"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="3.93721 2.50176"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-4.54651 -0.798704"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.34074 2.35361"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="5.68975 -3.55015"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.47146 -0.440502"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-6.0584 3.43152"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="1.32428 0.422647"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-3.31905 -1.15781"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-7.02894 -1.88352"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2578.77" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2578.765986"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="74" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="579.029 210.737 0"/>
          <Point WireName="8:L1_h1" Position="370.428 195.631 0"/>
          <Point WireName="9:M1_m1" Position="195.19 188.9 0"/>
          <Point WireName="4:G3_g3" Position="575.378 338.902 0"/>
          <Point WireName="5:H3_l3" Position="396.094 331.92 0"/>
          <Point WireName="6:M3_m3" Position="190.454 324.305 0"/>
          <Point WireName="1:H5_h5" Position="502.272 473.852 0"/>
          <Point WireName="2:L5_i5" Position="332.96 462.413 0"/>
          <Point WireName="3:M5_m5" Position="183.848 452.999 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="370.428 195.631 0 1" PositionInProbeFrame="25.5907 18.4392 0.177417 1"/>
          <MiddleWire PositionInImageFrame="396.094 331.92 0 1" PositionInProbeFrame="35.6917 16.5662 -0.381883 1"/>
          <MiddleWire PositionInImageFrame="332.96 462.413 0 1" PositionInProbeFrame="45.4788 21.3484 -0.234098 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.2245"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.437184"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.305855"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="2.8803 3.43226"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.02762 -0.0802301"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.73463 2.9432"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="5.16308 -2.52625"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-3.03682 0.277053"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-6.53728 4.22482"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.195122 1.85755"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-3.37339 -0.100281"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-7.2088 -1.20469"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2578.84" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2578.843529"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="75" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="576.869 207.89 0"/>
          <Point WireName="8:L1_h1" Position="368.176 193.882 0"/>
          <Point WireName="9:M1_m1" Position="194.69 187.691 0"/>
          <Point WireName="4:G3_g3" Position="573.187 336.213 0"/>
          <Point WireName="5:H3_l3" Position="395.121 330.193 0"/>
          <Point WireName="6:M3_m3" Position="189.635 321.989 0"/>
          <Point WireName="1:H5_h5" Position="500.036 471.826 0"/>
          <Point WireName="2:L5_i5" Position="329.011 460.661 0"/>
          <Point WireName="3:M5_m5" Position="183.143 450.76 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="368.176 193.882 0 1" PositionInProbeFrame="25.4519 18.7383 -0.0222911 1"/>
          <MiddleWire PositionInImageFrame="395.121 330.193 0 1" PositionInProbeFrame="35.5586 16.7432 -0.64531 1"/>
          <MiddleWire PositionInImageFrame="329.011 460.661 0 1" PositionInProbeFrame="45.3329 21.7645 -0.0637529 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.168059"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.704215"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.226744"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="3.47126 2.43809"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-0.386674 0.139353"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.46807 3.57493"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="5.72085 -3.36165"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-3.49558 0.27045"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-4.59252 3.75"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.707811 1.68513"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-2.94449 0.087181"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-5.15272 -1.60145"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2578.92" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2578.921629"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="76" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="576.196 205.295 0"/>
          <Point WireName="8:L1_h1" Position="365.035 192.554 0"/>
          <Point WireName="9:M1_m1" Position="193.234 185.943 0"/>
          <Point WireName="4:G3_g3" Position="572.162 333.76 0"/>
          <Point WireName="5:H3_l3" Position="397.455 328.083 0"/>
          <Point WireName="6:M3_m3" Position="187.55 319.903 0"/>
          <Point WireName="1:H5_h5" Position="499.733 469.641 0"/>
          <Point WireName="2:L5_i5" Position="325.962 458.734 0"/>
          <Point WireName="3:M5_m5" Position="181.613 449.031 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="365.035 192.554 0 1" PositionInProbeFrame="25.3843 18.951 0.160304 1"/>
          <MiddleWire PositionInImageFrame="397.455 328.083 0 1" PositionInProbeFrame="35.5142 16.5121 -0.183168 1"/>
          <MiddleWire PositionInImageFrame="325.962 458.734 0 1" PositionInProbeFrame="45.2603 22.0113 0.225795 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.148492"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.257399"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.451157"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="3.55844 0.34179"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-2.0022 -0.338124"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-6.1954 2.8841"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="5.6241 -5.30434"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.09849 -1.12713"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-5.77916 2.73263"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="1.49581 0.114359"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-4.24556 -0.935079"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-5.61729 -2.25077"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2579" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2578.999457"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="77" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="575.449 203.76 0"/>
          <Point WireName="8:L1_h1" Position="361.931 190.341 0"/>
          <Point WireName="9:M1_m1" Position="192.366 183.165 0"/>
          <Point WireName="4:G3_g3" Position="571.456 332.111 0"/>
          <Point WireName="5:H3_l3" Position="399.391 325.947 0"/>
          <Point WireName="6:M3_m3" Position="186.645 318.077 0"/>
          <Point WireName="1:H5_h5" Position="498.792 467.795 0"/>
          <Point WireName="2:L5_i5" Position="324.571 456.618 0"/>
          <Point WireName="3:M5_m5" Position="180.91 447.177 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="361.931 190.341 0 1" PositionInProbeFrame="25.2842 19.3121 0.29257 1"/>
          <MiddleWire PositionInImageFrame="399.391 325.947 0 1" PositionInProbeFrame="35.432 16.4823 -0.00959138 1"/>
          <MiddleWire PositionInImageFrame="324.571 456.618 0 1" PositionInProbeFrame="45.1671 22.2416 0.0983112 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.207372"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.236576"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.311102"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="5.0847 0.0541995"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.44341 -1.22649"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-4.76722 1.34646"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="7.18597 -5.70366"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.56841 -2.10656"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-4.39425 2.14988"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="2.82173 -0.480152"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-2.2084 -1.73605"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-4.03483 -2.85931"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2579.08" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2579.077914"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="78" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="574.764 202.426 0"/>
          <Point WireName="8:L1_h1" Position="360.159 189.004 0"/>
          <Point WireName="9:M1_m1" Position="191.186 182.086 0"/>
          <Point WireName="4:G3_g3" Position="570.632 331.232 0"/>
          <Point WireName="5:H3_l3" Position="399.708 324.43 0"/>
          <Point WireName="6:M3_m3" Position="185.699 317.168 0"/>
          <Point WireName="1:H5_h5" Position="498.061 466.521 0"/>
          <Point WireName="2:L5_i5" Position="323.537 455.177 0"/>
          <Point WireName="3:M5_m5" Position="180.123 446.493 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="360.159 189.004 0 1" PositionInProbeFrame="25.1813 19.4527 0.152534 1"/>
          <MiddleWire PositionInImageFrame="399.708 324.43 0 1" PositionInProbeFrame="35.3388 16.4756 -0.102072 1"/>
          <MiddleWire PositionInImageFrame="323.537 455.177 0 1" PositionInProbeFrame="45.0633 22.3598 -0.145806 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.0991589"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.303126"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.136767"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="5.36574 -0.136886"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-0.641977 -1.11611"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.03621 1.78256"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="7.43219 -5.43119"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.2065 -2.40914"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-4.32407 2.76427"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="3.25596 -0.531508"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-0.687662 -1.70081"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-3.70152 -2.00958"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2579.16" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2579.155486"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="79" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="574.241 202.541 0"/>
          <Point WireName="8:L1_h1" Position="359.811 189.907 0"/>
          <Point WireName="9:M1_m1" Position="191.182 183.523 0"/>
          <Point WireName="4:G3_g3" Position="570.121 331.82 0"/>
          <Point WireName="5:H3_l3" Position="400.861 325.64 0"/>
          <Point WireName="6:M3_m3" Position="185.723 318.859 0"/>
          <Point WireName="1:H5_h5" Position="497.301 466.84 0"/>
          <Point WireName="2:L5_i5" Position="323.069 456.297 0"/>
          <Point WireName="3:M5_m5" Position="180.458 447.96 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="359.811 189.907 0 1" PositionInProbeFrame="25.0895 19.4729 -0.189218 1"/>
          <MiddleWire PositionInImageFrame="400.861 325.64 0 1" PositionInProbeFrame="35.2507 16.3679 -0.250642 1"/>
          <MiddleWire PositionInImageFrame="323.069 456.297 0 1" PositionInProbeFrame="44.9724 22.3818 -0.464055 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.30352"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.358519"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.295335"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="4.94916 1.34341"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="1.32625 1.13943"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-4.91806 4.33167"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="6.9454 -3.48019"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.0412095 -0.0868321"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-4.2609 5.56423"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="2.44022 1.10435"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="0.557198 0.724591"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-3.40962 0.562658"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2579.23" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2579.233771"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="80" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="574.088 203.751 0"/>
          <Point WireName="8:L1_h1" Position="358.431 190.724 0"/>
          <Point WireName="9:M1_m1" Position="188.648 184.164 0"/>
          <Point WireName="4:G3_g3" Position="570.122 332.997 0"/>
          <Point WireName="5:H3_l3" Position="400.866 326.516 0"/>
          <Point WireName="6:M3_m3" Position="182.898 319.532 0"/>
          <Point WireName="1:H5_h5" Position="497.364 467.705 0"/>
          <Point WireName="2:L5_i5" Position="320.453 456.714 0"/>
          <Point WireName="3:M5_m5" Position="178.2 448.792 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="358.431 190.724 0 1" PositionInProbeFrame="25.426 19.6575 0.00536097 1"/>
          <MiddleWire PositionInImageFrame="400.866 326.516 0 1" PositionInProbeFrame="35.6004 16.4902 0.154628 1"/>
          <MiddleWire PositionInImageFrame="320.453 456.714 0 1" PositionInProbeFrame="45.2953 22.7366 0.0192484 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.221767"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.413134"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.327102"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="7.2658 -2.55067"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="1.03171 -2.61508"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.06811 0.955055"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="9.74487 -7.38581"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="4.20856 -3.73347"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-4.37261 2.24233"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.61622 -2.91029"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="0.117827 -3.29217"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-2.62618 -2.5792"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2579.31" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2579.311614"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="81" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="571.942 204.337 0"/>
          <Point WireName="8:L1_h1" Position="356.858 190.967 0"/>
          <Point WireName="9:M1_m1" Position="188.873 185.619 0"/>
          <Point WireName="4:G3_g3" Position="568.356 333.566 0"/>
          <Point WireName="5:H3_l3" Position="399.881 327.201 0"/>
          <Point WireName="6:M3_m3" Position="182.836 321.155 0"/>
          <Point WireName="1:H5_h5" Position="495.051 468.165 0"/>
          <Point WireName="2:L5_i5" Position="318.914 457.281 0"/>
          <Point WireName="3:M5_m5" Position="177.567 449.856 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="356.858 190.967 0 1" PositionInProbeFrame="25.1385 19.6413 -0.235376 1"/>
          <MiddleWire PositionInImageFrame="399.881 327.201 0 1" PositionInProbeFrame="35.311 16.3946 -0.221576 1"/>
          <MiddleWire PositionInImageFrame="318.914 457.281 0 1" PositionInProbeFrame="45.0146 22.6413 -0.334588 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.363941"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.313146"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.215063"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="4.10408 2.17618"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="0.737398 1.56536"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.82584 5.94513"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="6.77272 -2.68619"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.397317 0.669715"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-5.60811 7.3899"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="1.91149 1.56933"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-0.973089 1.12628"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-4.62318 1.99886"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2579.39" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2579.390286"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="82" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="571.163 206.177 0"/>
          <Point WireName="8:L1_h1" Position="355.577 192.478 0"/>
          <Point WireName="9:M1_m1" Position="190.789 188.754 0"/>
          <Point WireName="4:G3_g3" Position="567.67 335.539 0"/>
          <Point WireName="5:H3_l3" Position="402.043 329.254 0"/>
          <Point WireName="6:M3_m3" Position="184.739 323.803 0"/>
          <Point WireName="1:H5_h5" Position="495.469 470.1 0"/>
          <Point WireName="2:L5_i5" Position="318.977 459.514 0"/>
          <Point WireName="3:M5_m5" Position="178.748 451.828 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="355.577 192.478 0 1" PositionInProbeFrame="25.2639 19.7978 -0.181182 1"/>
          <MiddleWire PositionInImageFrame="402.043 329.254 0 1" PositionInProbeFrame="35.4473 16.2448 -0.22543 1"/>
          <MiddleWire PositionInImageFrame="318.977 459.514 0 1" PositionInProbeFrame="45.1474 22.6758 -0.443623 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.294492"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.331133"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.294914"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="3.24112 2.45423"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="1.04758 1.38558"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-3.97537 7.11765"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="5.87906 -2.28203"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.135566 0.879272"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-3.89438 8.0677"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="2.00129 1.86087"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="0.00863777 1.6025"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-3.75511 1.99369"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2579.47" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2579.468043"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="83" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="571.889 208.86 0"/>
          <Point WireName="8:L1_h1" Position="352.814 195.379 0"/>
          <Point WireName="9:M1_m1" Position="188.461 190.851 0"/>
          <Point WireName="4:G3_g3" Position="568.74 338.166 0"/>
          <Point WireName="5:H3_l3" Position="402.449 332.396 0"/>
          <Point WireName="6:M3_m3" Position="183.197 325.879 0"/>
          <Point WireName="1:H5_h5" Position="496.016 472.968 0"/>
          <Point WireName="2:L5_i5" Position="316.971 462.624 0"/>
          <Point WireName="3:M5_m5" Position="178.184 454.131 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="352.814 195.379 0 1" PositionInProbeFrame="25.6798 19.8555 -0.0426965 1"/>
          <MiddleWire PositionInImageFrame="402.449 332.396 0 1" PositionInProbeFrame="35.8646 16.1155 -0.313919 1"/>
          <MiddleWire PositionInImageFrame="316.971 462.624 0 1" PositionInProbeFrame="45.567 22.7174 -0.232696 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.269403"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.396694"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.227802"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="3.00146 -0.21144"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.87116 -1.34798"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.23172 3.28652"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="5.79409 -5.01224"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.89354 -1.64219"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-6.55323 4.20706"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="1.21172 -0.733276"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-2.46204 -0.97107"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-5.62415 -1.64797"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2579.55" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2579.546557"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="84" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="570.82 210.542 0"/>
          <Point WireName="8:L1_h1" Position="350.014 197.895 0"/>
          <Point WireName="9:M1_m1" Position="186.786 192.651 0"/>
          <Point WireName="4:G3_g3" Position="567.633 339.456 0"/>
          <Point WireName="5:H3_l3" Position="403.01 334.267 0"/>
          <Point WireName="6:M3_m3" Position="181.836 327.945 0"/>
          <Point WireName="1:H5_h5" Position="495.546 474.196 0"/>
          <Point WireName="2:L5_i5" Position="314.833 464.745 0"/>
          <Point WireName="3:M5_m5" Position="177.221 456.234 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="350.014 197.895 0 1" PositionInProbeFrame="25.6125 20.3548 0.0762856 1"/>
          <MiddleWire PositionInImageFrame="403.01 334.267 0 1" PositionInProbeFrame="35.8094 16.3731 -0.13817 1"/>
          <MiddleWire PositionInImageFrame="314.833 464.745 0 1" PositionInProbeFrame="45.4994 23.222 -0.063271 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.165822"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.407735"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.239471"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="6.86696 2.31643"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="0.760981 2.08003"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-3.97965 5.9971"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="9.63822 -2.87538"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="3.03047 1.06966"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-2.97191 7.18545"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.70658 1.35476"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="0.863335 2.06969"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-1.62941 1.36963"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2579.62" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2579.624643"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="85" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="570.493 212.951 0"/>
          <Point WireName="8:L1_h1" Position="348.34 200.832 0"/>
          <Point WireName="9:M1_m1" Position="185.267 196.018 0"/>
          <Point WireName="4:G3_g3" Position="567.689 341.625 0"/>
          <Point WireName="5:H3_l3" Position="403.97 336.928 0"/>
          <Point WireName="6:M3_m3" Position="180.671 331.13 0"/>
          <Point WireName="1:H5_h5" Position="494.957 476.205 0"/>
          <Point WireName="2:L5_i5" Position="312.212 467.62 0"/>
          <Point WireName="3:M5_m5" Position="177.181 457.482 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="348.34 200.832 0 1" PositionInProbeFrame="26.0103 20.4352 -0.214644 1"/>
          <MiddleWire PositionInImageFrame="403.97 336.928 0 1" PositionInProbeFrame="36.2187 16.2998 -0.336627 1"/>
          <MiddleWire PositionInImageFrame="312.212 467.62 0 1" PositionInProbeFrame="45.8919 23.4436 -0.0184725 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.288167"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.545575"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.231415"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="6.89145 -0.881507"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="1.81664 -0.251916"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.15178 4.10235"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.1447 -6.30587"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.82852 -1.87653"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-3.68983 5.11645"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.66776 -2.17121"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="0.762268 -0.311952"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-1.12173 -2.6298"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2579.7" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2579.702971"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="86" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="569.455 216.286 0"/>
          <Point WireName="8:L1_h1" Position="346.068 203.12 0"/>
          <Point WireName="9:M1_m1" Position="183.502 197.982 0"/>
          <Point WireName="4:G3_g3" Position="565.529 345.08 0"/>
          <Point WireName="5:H3_l3" Position="403.892 339.341 0"/>
          <Point WireName="6:M3_m3" Position="178.84 332.774 0"/>
          <Point WireName="1:H5_h5" Position="493.656 479.858 0"/>
          <Point WireName="2:L5_i5" Position="309.268 469.648 0"/>
          <Point WireName="3:M5_m5" Position="172.971 460.647 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="346.068 203.12 0 1" PositionInProbeFrame="26.1113 20.4475 -0.466627 1"/>
          <MiddleWire PositionInImageFrame="403.892 339.341 0 1" PositionInProbeFrame="36.3257 16.0832 -0.411576 1"/>
          <MiddleWire PositionInImageFrame="309.268 469.648 0 1" PositionInProbeFrame="45.9986 23.3686 -0.387682 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.55961"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.492832"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.250754"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="5.17997 1.33435"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="1.22498 0.738499"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.57719 4.40917"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="7.14623 -3.97927"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.44032 -0.95065"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-6.347 5.09318"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="3.36483 0.253347"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-1.43397 0.33122"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-6.32396 -1.14188"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2579.78" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2579.780614"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="87" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="568.052 218.268 0"/>
          <Point WireName="8:L1_h1" Position="341.581 204.978 0"/>
          <Point WireName="9:M1_m1" Position="183.607 199.522 0"/>
          <Point WireName="4:G3_g3" Position="563.758 347.193 0"/>
          <Point WireName="5:H3_l3" Position="405.87 341.58 0"/>
          <Point WireName="6:M3_m3" Position="178.362 334.329 0"/>
          <Point WireName="1:H5_h5" Position="492.068 482.08 0"/>
          <Point WireName="2:L5_i5" Position="306.622 471.534 0"/>
          <Point WireName="3:M5_m5" Position="173.659 462.916 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="341.581 204.978 0 1" PositionInProbeFrame="26.2533 20.9952 -0.0728217 1"/>
          <MiddleWire PositionInImageFrame="405.87 341.58 0 1" PositionInProbeFrame="36.5073 16.105 -0.141679 1"/>
          <MiddleWire PositionInImageFrame="306.622 471.534 0 1" PositionInProbeFrame="46.1365 23.8561 -0.145374 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.139442"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.374996"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.124749"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="6.84351 0.563671"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="1.08691 0.64189"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-4.47789 4.41724"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="8.81411 -4.59635"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.55143 -1.02626"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-3.45818 5.13877"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.57566 -0.0290803"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="0.830604 0.370212"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-1.89657 -0.360196"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2579.86" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2579.859443"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="88" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="568.759 219.437 0"/>
          <Point WireName="8:L1_h1" Position="338.067 206.327 0"/>
          <Point WireName="9:M1_m1" Position="183.359 201.626 0"/>
          <Point WireName="4:G3_g3" Position="564.424 348.783 0"/>
          <Point WireName="5:H3_l3" Position="409.567 343.752 0"/>
          <Point WireName="6:M3_m3" Position="178.229 335.458 0"/>
          <Point WireName="1:H5_h5" Position="492.77 483.414 0"/>
          <Point WireName="2:L5_i5" Position="304.495 472.914 0"/>
          <Point WireName="3:M5_m5" Position="173.307 464.108 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="338.067 206.327 0 1" PositionInProbeFrame="26.5471 21.1707 -0.165715 1"/>
          <MiddleWire PositionInImageFrame="409.567 343.752 0 1" PositionInProbeFrame="36.8097 15.7003 -0.310007 1"/>
          <MiddleWire PositionInImageFrame="304.495 472.914 0 1" PositionInProbeFrame="46.4431 23.8549 -0.392323 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.272867"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.477726"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.253302"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="6.1459 -1.66608"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="0.282188 -1.9306"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-6.06206 1.84448"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="7.67285 -6.42881"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.103022 -3.04473"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-5.33052 1.56758"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="4.07874 -2.35379"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-0.195013 -2.34087"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-4.39096 -3.89164"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2579.94" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2579.937243"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="89" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="567.669 219.713 0"/>
          <Point WireName="8:L1_h1" Position="334.561 207.272 0"/>
          <Point WireName="9:M1_m1" Position="181.646 201.572 0"/>
          <Point WireName="4:G3_g3" Position="563.211 349.833 0"/>
          <Point WireName="5:H3_l3" Position="409.963 344.038 0"/>
          <Point WireName="6:M3_m3" Position="176.445 334.936 0"/>
          <Point WireName="1:H5_h5" Position="491.629 484.16 0"/>
          <Point WireName="2:L5_i5" Position="300.981 472.914 0"/>
          <Point WireName="3:M5_m5" Position="171.973 463.75 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="334.561 207.272 0 1" PositionInProbeFrame="26.2767 21.3249 -0.167713 1"/>
          <MiddleWire PositionInImageFrame="409.963 344.038 0 1" PositionInProbeFrame="36.5588 15.5689 -0.332912 1"/>
          <MiddleWire PositionInImageFrame="300.981 472.914 0 1" PositionInProbeFrame="46.1708 24.0511 -0.243176 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.356085"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.418189"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.190933"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="5.072 1.88782"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.29319 2.66105"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-7.7928 5.49426"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="6.60633 -2.09353"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.31304 0.580663"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-7.00147 4.75657"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="3.20987 1.75593"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-1.95693 1.31967"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-5.48094 -0.531958"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2580.02" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2580.015671"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="90" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="566.441 219.172 0"/>
          <Point WireName="8:L1_h1" Position="333.127 207.393 0"/>
          <Point WireName="9:M1_m1" Position="181.653 202.105 0"/>
          <Point WireName="4:G3_g3" Position="562.019 349.894 0"/>
          <Point WireName="5:H3_l3" Position="412.107 344.073 0"/>
          <Point WireName="6:M3_m3" Position="176.916 336.151 0"/>
          <Point WireName="1:H5_h5" Position="490.898 484.246 0"/>
          <Point WireName="2:L5_i5" Position="298.902 473.38 0"/>
          <Point WireName="3:M5_m5" Position="173.177 464.883 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="333.127 207.393 0 1" PositionInProbeFrame="26.624 21.6763 -0.393264 1"/>
          <MiddleWire PositionInImageFrame="412.107 344.073 0 1" PositionInProbeFrame="36.9298 15.651 -0.314451 1"/>
          <MiddleWire PositionInImageFrame="298.902 473.38 0 1" PositionInProbeFrame="46.5145 24.5478 -0.133843 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.455974"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.609378"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.286395"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="7.31437 -3.68062"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="2.95969 -1.82182"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-4.33796 1.47833"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="9.02593 -7.05223"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.01426 -4.36217"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-2.94151 1.42989"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="6.22782 -3.0906"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="1.58362 -2.79665"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-0.546974 -3.93214"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2580.09" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2580.093286"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="91" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="565.993 220.499 0"/>
          <Point WireName="8:L1_h1" Position="331.949 207.456 0"/>
          <Point WireName="9:M1_m1" Position="180.57 201.911 0"/>
          <Point WireName="4:G3_g3" Position="562.335 350.982 0"/>
          <Point WireName="5:H3_l3" Position="413.216 345.759 0"/>
          <Point WireName="6:M3_m3" Position="176.383 336.26 0"/>
          <Point WireName="1:H5_h5" Position="490.262 485.974 0"/>
          <Point WireName="2:L5_i5" Position="297.503 474.171 0"/>
          <Point WireName="3:M5_m5" Position="172.944 465.4 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="331.949 207.456 0 1" PositionInProbeFrame="26.3181 21.6744 -0.724293 1"/>
          <MiddleWire PositionInImageFrame="413.216 345.759 0 1" PositionInProbeFrame="36.6163 15.5044 -0.535038 1"/>
          <MiddleWire PositionInImageFrame="297.503 474.171 0 1" PositionInProbeFrame="46.2163 24.5464 -0.337041 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.783563"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.688594"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.185783"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="6.44947 2.26283"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="3.80145 2.37731"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.79561 4.8944"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="8.60999 -1.3677"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.143586 1.39072"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-4.16411 5.1307"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="4.55158 3.04867"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="1.11145 2.00981"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-1.78465 0.15736"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2580.17" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2580.171557"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="92" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="565.669 220.342 0"/>
          <Point WireName="8:L1_h1" Position="328.788 207.682 0"/>
          <Point WireName="9:M1_m1" Position="179.586 202.9 0"/>
          <Point WireName="4:G3_g3" Position="561.756 350.71 0"/>
          <Point WireName="5:H3_l3" Position="413.202 346.295 0"/>
          <Point WireName="6:M3_m3" Position="175.293 337.487 0"/>
          <Point WireName="1:H5_h5" Position="489.805 485.984 0"/>
          <Point WireName="2:L5_i5" Position="295.16 475.345 0"/>
          <Point WireName="3:M5_m5" Position="172.693 466.095 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="328.788 207.682 0 1" PositionInProbeFrame="26.3216 21.7515 -0.349943 1"/>
          <MiddleWire PositionInImageFrame="413.202 346.295 0 1" PositionInProbeFrame="36.6306 15.3392 -0.435548 1"/>
          <MiddleWire PositionInImageFrame="295.16 475.345 0 1" PositionInProbeFrame="46.2208 24.6004 0.0423565 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.490652"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.546903"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.378737"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="4.74234 1.85147"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-0.699657 2.50932"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-8.17312 5.88329"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="6.72275 -1.88988"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.60637 1.76415"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-6.57398 6.36058"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="2.85894 2.85324"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-2.3072 3.11771"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-3.28087 0.859157"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2580.25" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2580.249657"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="93" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="565.289 221.287 0"/>
          <Point WireName="8:L1_h1" Position="326.813 208.933 0"/>
          <Point WireName="9:M1_m1" Position="179.859 203.783 0"/>
          <Point WireName="4:G3_g3" Position="561.445 351.41 0"/>
          <Point WireName="5:H3_l3" Position="415.223 346.714 0"/>
          <Point WireName="6:M3_m3" Position="175.068 338.581 0"/>
          <Point WireName="1:H5_h5" Position="490.413 486.493 0"/>
          <Point WireName="2:L5_i5" Position="295.313 475.916 0"/>
          <Point WireName="3:M5_m5" Position="172.295 467.393 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="326.813 208.933 0 1" PositionInProbeFrame="26.6271 21.9888 -0.315392 1"/>
          <MiddleWire PositionInImageFrame="415.223 346.714 0 1" PositionInProbeFrame="36.9506 15.2434 -0.362469 1"/>
          <MiddleWire PositionInImageFrame="295.313 475.916 0 1" PositionInProbeFrame="46.5286 24.6697 -0.293458 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.382251"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.499719"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.0580989"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="5.42123 -1.33513"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="0.0258131 -0.334013"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-6.84887 2.5422"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="7.43755 -5.32526"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.29635 -2.08587"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-5.77901 3.22714"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="4.45922 -0.791968"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="0.232402 -0.432232"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-2.69128 -2.07384"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2580.33" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2580.328186"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="94" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="564.635 222.145 0"/>
          <Point WireName="8:L1_h1" Position="326.027 209.111 0"/>
          <Point WireName="9:M1_m1" Position="180.3 203.979 0"/>
          <Point WireName="4:G3_g3" Position="561.147 351.991 0"/>
          <Point WireName="5:H3_l3" Position="417.996 347.41 0"/>
          <Point WireName="6:M3_m3" Position="175.532 338.235 0"/>
          <Point WireName="1:H5_h5" Position="490.165 487.019 0"/>
          <Point WireName="2:L5_i5" Position="294.658 475.454 0"/>
          <Point WireName="3:M5_m5" Position="172.395 467.373 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="326.027 209.111 0 1" PositionInProbeFrame="26.8353 22.1718 -0.220312 1"/>
          <MiddleWire PositionInImageFrame="417.996 347.41 0 1" PositionInProbeFrame="37.193 15.1668 0.0295003 1"/>
          <MiddleWire PositionInImageFrame="294.658 475.454 0 1" PositionInProbeFrame="46.7317 24.8831 -0.190668 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.333686"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.476935"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.318943"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="6.26526 -3.82734"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="0.895507 -2.94265"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-4.94048 0.273325"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="8.90994 -8.07829"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="4.00355 -4.41018"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-3.57528 0.432295"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="6.24941 -3.43612"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="1.73164 -3.60402"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-0.579211 -4.52684"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2580.41" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2580.405829"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="95" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="564.619 221.579 0"/>
          <Point WireName="8:L1_h1" Position="323.189 207.497 0"/>
          <Point WireName="9:M1_m1" Position="179.403 202.481 0"/>
          <Point WireName="4:G3_g3" Position="560.76 351.328 0"/>
          <Point WireName="5:H3_l3" Position="420.026 346.584 0"/>
          <Point WireName="6:M3_m3" Position="174.438 336.608 0"/>
          <Point WireName="1:H5_h5" Position="490.359 486.24 0"/>
          <Point WireName="2:L5_i5" Position="292.658 473.75 0"/>
          <Point WireName="3:M5_m5" Position="171.829 465.767 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="323.189 207.497 0 1" PositionInProbeFrame="26.696 22.2931 -0.406937 1"/>
          <MiddleWire PositionInImageFrame="420.026 346.584 0 1" PositionInProbeFrame="37.0428 14.8565 -0.136881 1"/>
          <MiddleWire PositionInImageFrame="292.658 473.75 0 1" PositionInProbeFrame="46.6059 24.8775 -0.417783 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.497581"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.381212"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.318331"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="5.46241 -1.65788"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="0.691722 -2.68431"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-6.53437 -0.165733"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="7.20809 -6.03941"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.05533 -3.35915"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-5.89514 -0.169532"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="4.61522 -1.82651"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="0.708491 -3.62486"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-2.89887 -5.1413"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2580.48" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2580.484186"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="96" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="564.176 220.656 0"/>
          <Point WireName="8:L1_h1" Position="320.459 207.504 0"/>
          <Point WireName="9:M1_m1" Position="179.591 202.923 0"/>
          <Point WireName="4:G3_g3" Position="559.397 350.505 0"/>
          <Point WireName="5:H3_l3" Position="420.557 346.774 0"/>
          <Point WireName="6:M3_m3" Position="175.14 336.684 0"/>
          <Point WireName="1:H5_h5" Position="489.026 485.703 0"/>
          <Point WireName="2:L5_i5" Position="290.713 473.679 0"/>
          <Point WireName="3:M5_m5" Position="173.291 466.234 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="320.459 207.504 0 1" PositionInProbeFrame="26.402 22.7209 -0.211879 1"/>
          <MiddleWire PositionInImageFrame="420.557 346.774 0 1" PositionInProbeFrame="36.7774 15.0148 -0.191818 1"/>
          <MiddleWire PositionInImageFrame="290.713 473.679 0 1" PositionInProbeFrame="46.3077 25.3364 -0.152435 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.253333"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.484842"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.315045"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="7.78732 0.627864"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="2.05319 1.3034"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-3.61652 4.57783"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="8.94754 -3.63549"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="3.20645 0.36647"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-2.12846 4.22636"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="6.7122 1.06372"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="3.22805 0.360539"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="1.96171 -0.336108"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2580.56" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2580.562000"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="97" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="564.372 220.894 0"/>
          <Point WireName="8:L1_h1" Position="318.298 207.873 0"/>
          <Point WireName="9:M1_m1" Position="179.582 203.1 0"/>
          <Point WireName="4:G3_g3" Position="560.078 351.092 0"/>
          <Point WireName="5:H3_l3" Position="422.888 347.349 0"/>
          <Point WireName="6:M3_m3" Position="175.488 335.969 0"/>
          <Point WireName="1:H5_h5" Position="489.506 485.43 0"/>
          <Point WireName="2:L5_i5" Position="287.257 473.461 0"/>
          <Point WireName="3:M5_m5" Position="172.169 465.127 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="318.298 207.873 0 1" PositionInProbeFrame="26.5347 22.8562 -0.0737358 1"/>
          <MiddleWire PositionInImageFrame="422.888 347.349 0 1" PositionInProbeFrame="36.9032 14.8131 -0.138875 1"/>
          <MiddleWire PositionInImageFrame="287.257 473.461 0 1" PositionInProbeFrame="46.4509 25.4758 0.204924 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.0876968"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.446757"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.507337"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="7.50627 -0.359746"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="0.711135 -0.110272"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-4.06334 2.54566"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="8.84142 -4.29505"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="3.34559 -0.733521"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-2.52837 1.28202"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="6.10259 -0.640273"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-0.144321 -1.73817"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-0.217634 -3.69253"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2580.64" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2580.640543"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="98" SegmentationStatus="Failed"/>
      <Frame Index="99" SegmentationStatus="Failed"/>
      <Frame Index="100" SegmentationStatus="Failed"/>
      <Frame Index="101" SegmentationStatus="Failed"/>
      <Frame Index="102" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="565.096 219.393 0"/>
          <Point WireName="8:L1_h1" Position="312.346 208.393 0"/>
          <Point WireName="9:M1_m1" Position="181.109 202.569 0"/>
          <Point WireName="4:G3_g3" Position="561.151 350.052 0"/>
          <Point WireName="5:H3_l3" Position="431.628 346.25 0"/>
          <Point WireName="6:M3_m3" Position="176.68 338.02 0"/>
          <Point WireName="1:H5_h5" Position="492.268 484.794 0"/>
          <Point WireName="2:L5_i5" Position="284.586 474.32 0"/>
          <Point WireName="3:M5_m5" Position="174.486 466 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="312.346 208.393 0 1" PositionInProbeFrame="26.4228 23.3453 -0.323204 1"/>
          <MiddleWire PositionInImageFrame="431.628 346.25 0 1" PositionInProbeFrame="36.8078 14.1161 -0.364372 1"/>
          <MiddleWire PositionInImageFrame="284.586 474.32 0 1" PositionInProbeFrame="46.3556 25.7351 -0.254768 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.356275"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.610049"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.206824"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="7.40472 0.203865"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="2.33043 1.91438"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-3.33812 2.53443"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="8.59505 -3.31524"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.89657 -0.813882"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-2.63215 3.80736"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="7.05509 0.440886"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="2.49025 0.390835"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="0.309282 -2.39094"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2581.03" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2581.030486"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="103" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="565.121 220.29 0"/>
          <Point WireName="8:L1_h1" Position="310.619 208.438 0"/>
          <Point WireName="9:M1_m1" Position="182.375 203 0"/>
          <Point WireName="4:G3_g3" Position="561.192 350.797 0"/>
          <Point WireName="5:H3_l3" Position="434.905 347.49 0"/>
          <Point WireName="6:M3_m3" Position="177.039 337.776 0"/>
          <Point WireName="1:H5_h5" Position="491.8 484.739 0"/>
          <Point WireName="2:L5_i5" Position="283.708 474.34 0"/>
          <Point WireName="3:M5_m5" Position="175.5 466 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="310.619 208.438 0 1" PositionInProbeFrame="26.602 23.3735 -0.128984 1"/>
          <MiddleWire PositionInImageFrame="434.905 347.49 0 1" PositionInProbeFrame="37.0166 13.705 -0.109752 1"/>
          <MiddleWire PositionInImageFrame="283.708 474.34 0 1" PositionInProbeFrame="46.5326 25.6868 -0.216603 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.154965"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.360137"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.177335"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="5.2629 -1.60699"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-0.256748 -0.423266"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-4.24911 0.643835"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="6.58105 -5.27807"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.61238 -2.23313"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-4.33815 1.24146"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="4.64266 -2.25755"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="0.831268 -1.96085"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-0.629009 -4.71261"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2581.11" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2581.109057"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="104" SegmentationStatus="Failed"/>
      <Frame Index="105" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="565.966 220.032 0"/>
          <Point WireName="8:L1_h1" Position="308.153 208.709 0"/>
          <Point WireName="9:M1_m1" Position="183.081 203.191 0"/>
          <Point WireName="4:G3_g3" Position="562.075 350.63 0"/>
          <Point WireName="5:H3_l3" Position="438.931 348.253 0"/>
          <Point WireName="6:M3_m3" Position="178.265 337.797 0"/>
          <Point WireName="1:H5_h5" Position="492.414 484.869 0"/>
          <Point WireName="2:L5_i5" Position="281.253 474.356 0"/>
          <Point WireName="3:M5_m5" Position="178.285 466.653 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="308.153 208.709 0 1" PositionInProbeFrame="26.4065 23.8356 -0.105453 1"/>
          <MiddleWire PositionInImageFrame="438.931 348.253 0 1" PositionInProbeFrame="36.8443 13.6828 -0.101991 1"/>
          <MiddleWire PositionInImageFrame="281.253 474.356 0 1" PositionInProbeFrame="46.3476 26.2651 0.24886 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.277995"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.5867"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.698874"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="8.75424 0.558715"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="2.83617 2.51878"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-0.915917 3.39806"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.1576 -3.02064"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="5.39809 0.844617"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-0.437103 3.82709"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="7.99364 0.321198"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="3.36118 0.698689"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="4.87692 -1.49497"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2581.27" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2581.265643"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="106" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="566.655 219.638 0"/>
          <Point WireName="8:L1_h1" Position="307.045 208.308 0"/>
          <Point WireName="9:M1_m1" Position="182.227 202.499 0"/>
          <Point WireName="4:G3_g3" Position="562.655 350.221 0"/>
          <Point WireName="5:H3_l3" Position="440.917 347.988 0"/>
          <Point WireName="6:M3_m3" Position="177.853 337.561 0"/>
          <Point WireName="1:H5_h5" Position="493.399 484.632 0"/>
          <Point WireName="2:L5_i5" Position="280.65 473.511 0"/>
          <Point WireName="3:M5_m5" Position="176.868 466.268 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="307.045 208.308 0 1" PositionInProbeFrame="26.5028 23.6911 -0.324221 1"/>
          <MiddleWire PositionInImageFrame="440.917 347.988 0 1" PositionInProbeFrame="36.9156 13.3067 -0.208389 1"/>
          <MiddleWire PositionInImageFrame="280.65 473.511 0 1" PositionInProbeFrame="46.4511 25.9874 -0.100132 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.326044"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.462275"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.254064"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="6.85613 -0.313642"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="1.28002 0.766314"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-4.27555 0.784065"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="7.69282 -3.93398"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.97152 -0.498733"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-3.81346 1.64227"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.48824 -0.686718"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="0.952959 -1.63617"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="0.037507 -3.85362"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2581.34" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2581.343286"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="107" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="565.471 218.842 0"/>
          <Point WireName="8:L1_h1" Position="303.047 207.865 0"/>
          <Point WireName="9:M1_m1" Position="179.776 202.676 0"/>
          <Point WireName="4:G3_g3" Position="562.389 349.32 0"/>
          <Point WireName="5:H3_l3" Position="441.293 347.676 0"/>
          <Point WireName="6:M3_m3" Position="176.339 338.422 0"/>
          <Point WireName="1:H5_h5" Position="492.699 484.037 0"/>
          <Point WireName="2:L5_i5" Position="278.095 472.948 0"/>
          <Point WireName="3:M5_m5" Position="174.102 466.223 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="303.047 207.865 0 1" PositionInProbeFrame="26.2297 23.9594 -0.245038 1"/>
          <MiddleWire PositionInImageFrame="441.293 347.676 0 1" PositionInProbeFrame="36.6331 13.3296 -0.262275 1"/>
          <MiddleWire PositionInImageFrame="278.095 472.948 0 1" PositionInProbeFrame="46.1776 26.1166 -0.215052 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.395517"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.588799"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.138181"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="7.0997 2.87559"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="0.117846 4.03047"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.28638 4.43914"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="8.70097 -0.855442"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.27652 2.94677"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-4.04061 5.97619"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.91262 2.608"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="0.53357 1.45517"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-1.59524 -0.432618"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2581.42" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2581.421486"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="108" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="564.13 218.807 0"/>
          <Point WireName="8:L1_h1" Position="302.029 207.607 0"/>
          <Point WireName="9:M1_m1" Position="180.626 203.062 0"/>
          <Point WireName="4:G3_g3" Position="561.568 348.921 0"/>
          <Point WireName="5:H3_l3" Position="443.029 347.296 0"/>
          <Point WireName="6:M3_m3" Position="176.916 340.175 0"/>
          <Point WireName="1:H5_h5" Position="491.634 484.619 0"/>
          <Point WireName="2:L5_i5" Position="277.438 473.322 0"/>
          <Point WireName="3:M5_m5" Position="172.057 466 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="302.029 207.607 0 1" PositionInProbeFrame="26.4883 23.9899 -0.293846 1"/>
          <MiddleWire PositionInImageFrame="443.029 347.296 0 1" PositionInProbeFrame="36.9428 13.1384 -0.188824 1"/>
          <MiddleWire PositionInImageFrame="277.438 473.322 0 1" PositionInProbeFrame="46.4202 26.0362 -0.732012 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.319508"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.462895"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.473973"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="5.02847 -1.64323"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-0.234831 0.289012"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.22385 1.69676"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="7.564 -5.72788"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.09741 -1.57062"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-3.83703 4.61187"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="4.93592 -1.04611"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="1.26598 -1.5791"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-3.59827 -3.76123"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2581.5" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2581.499414"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="109" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="564.57 218.896 0"/>
          <Point WireName="8:L1_h1" Position="300.695 207.042 0"/>
          <Point WireName="9:M1_m1" Position="179.672 202.451 0"/>
          <Point WireName="4:G3_g3" Position="562.409 349.149 0"/>
          <Point WireName="5:H3_l3" Position="445.039 346.881 0"/>
          <Point WireName="6:M3_m3" Position="176.444 339.171 0"/>
          <Point WireName="1:H5_h5" Position="491.898 484.845 0"/>
          <Point WireName="2:L5_i5" Position="276.222 473.319 0"/>
          <Point WireName="3:M5_m5" Position="176.266 466.232 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="300.695 207.042 0 1" PositionInProbeFrame="26.1629 24.215 -0.349568 1"/>
          <MiddleWire PositionInImageFrame="445.039 346.881 0 1" PositionInProbeFrame="36.6116 13.1602 -0.133418 1"/>
          <MiddleWire PositionInImageFrame="276.222 473.319 0 1" PositionInProbeFrame="46.1163 26.4912 -0.0376113 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.455384"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.605259"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.424192"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="7.44066 3.20149"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="1.55964 4.10162"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-4.17576 5.20992"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.181 -0.752181"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="4.70146 2.51119"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-2.50354 7.72314"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="6.78416 3.81295"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="2.46865 2.73588"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="2.22008 0.577431"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2581.58" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2581.577971"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="110" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="564.81 218.343 0"/>
          <Point WireName="8:L1_h1" Position="299.674 206.256 0"/>
          <Point WireName="9:M1_m1" Position="180.79 202.032 0"/>
          <Point WireName="4:G3_g3" Position="561.603 348.625 0"/>
          <Point WireName="5:H3_l3" Position="445.4 345.982 0"/>
          <Point WireName="6:M3_m3" Position="175.795 337.363 0"/>
          <Point WireName="1:H5_h5" Position="491.36 485.534 0"/>
          <Point WireName="2:L5_i5" Position="274.424 472.844 0"/>
          <Point WireName="3:M5_m5" Position="174.226 465.957 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="299.674 206.256 0 1" PositionInProbeFrame="26.3945 24.1685 -0.323218 1"/>
          <MiddleWire PositionInImageFrame="445.4 345.982 0 1" PositionInProbeFrame="36.8528 12.885 -0.236653 1"/>
          <MiddleWire PositionInImageFrame="274.424 472.844 0 1" PositionInProbeFrame="46.343 26.3274 -0.307203 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.347072"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.464405"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.0722998"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="5.3025 -0.671234"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-0.201131 0.195411"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.45541 1.64072"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="7.04674 -4.60335"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.97228 -1.75195"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-5.4996 2.75806"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="3.96479 1.1954"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-0.115768 -0.875349"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-2.11849 -2.86252"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2581.66" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2581.655643"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="111" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="564.635 218.515 0"/>
          <Point WireName="8:L1_h1" Position="297.662 205.956 0"/>
          <Point WireName="9:M1_m1" Position="179.848 201.61 0"/>
          <Point WireName="4:G3_g3" Position="561.276 348.621 0"/>
          <Point WireName="5:H3_l3" Position="447.667 345.86 0"/>
          <Point WireName="6:M3_m3" Position="176.515 336.392 0"/>
          <Point WireName="1:H5_h5" Position="491.299 485.433 0"/>
          <Point WireName="2:L5_i5" Position="272.888 472.254 0"/>
          <Point WireName="3:M5_m5" Position="172.927 464.829 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="297.662 205.956 0 1" PositionInProbeFrame="26.3486 24.8769 -0.207306 1"/>
          <MiddleWire PositionInImageFrame="447.667 345.86 0 1" PositionInProbeFrame="36.835 13.3246 0.0709329 1"/>
          <MiddleWire PositionInImageFrame="272.888 472.254 0 1" PositionInProbeFrame="46.294 27.001 -0.26026 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.423327"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.890401"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.534783"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="12.7086 -0.0472513"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="5.80537 0.607363"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="1.14773 2.01101"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="14.4173 -4.14741"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="10.7095 -1.32414"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="2.88292 2.58678"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="11.7124 1.61919"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="6.44862 -0.730536"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="4.36239 -3.18261"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2581.73" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2581.734214"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="112" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="565.133 218.377 0"/>
          <Point WireName="8:L1_h1" Position="295.456 205.009 0"/>
          <Point WireName="9:M1_m1" Position="178.867 200.09 0"/>
          <Point WireName="4:G3_g3" Position="560.291 348.139 0"/>
          <Point WireName="5:H3_l3" Position="450.482 346.094 0"/>
          <Point WireName="6:M3_m3" Position="175.992 336.773 0"/>
          <Point WireName="1:H5_h5" Position="491.773 483.349 0"/>
          <Point WireName="2:L5_i5" Position="270.729 470.852 0"/>
          <Point WireName="3:M5_m5" Position="174.173 464 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="295.456 205.009 0 1" PositionInProbeFrame="26.4702 24.7642 -0.285807 1"/>
          <MiddleWire PositionInImageFrame="450.482 346.094 0 1" PositionInProbeFrame="36.9935 12.8015 0.248681 1"/>
          <MiddleWire PositionInImageFrame="270.729 470.852 0 1" PositionInProbeFrame="46.4267 27.0192 0.0248426 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.309781"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.643064"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.569573"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="10.1787 -2.15965"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="2.68153 -2.00745"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-2.84968 -1.19865"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.4763 -6.61"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="8.06351 -3.1165"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-0.584844 1.27332"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="9.30503 -2.40322"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="3.18651 -3.81641"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="2.73632 -5.7117"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2581.81" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2581.812329"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="113" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="564.537 216.332 0"/>
          <Point WireName="8:L1_h1" Position="293.238 203.366 0"/>
          <Point WireName="9:M1_m1" Position="177.671 198.91 0"/>
          <Point WireName="4:G3_g3" Position="560.021 346.239 0"/>
          <Point WireName="5:H3_l3" Position="452.236 345.205 0"/>
          <Point WireName="6:M3_m3" Position="174.939 335.541 0"/>
          <Point WireName="1:H5_h5" Position="491.513 481.665 0"/>
          <Point WireName="2:L5_i5" Position="268.515 470.02 0"/>
          <Point WireName="3:M5_m5" Position="174.007 463 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="293.238 203.366 0 1" PositionInProbeFrame="26.0745 24.7906 -0.332233 1"/>
          <MiddleWire PositionInImageFrame="452.236 345.205 0 1" PositionInProbeFrame="36.5708 12.5203 0.364617 1"/>
          <MiddleWire PositionInImageFrame="268.515 470.02 0 1" PositionInProbeFrame="46.0474 27.035 0.182508 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.334998"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.508366"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.518337"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="8.70995 2.07428"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="1.10065 1.64116"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-4.86948 2.39429"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="8.8686 -2.2595"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="6.96784 1.73947"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-2.92781 4.78459"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="7.24817 1.88389"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="0.445589 0.514437"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="0.814603 -1.99595"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2581.89" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2581.890700"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="114" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="563.624 215.691 0"/>
          <Point WireName="8:L1_h1" Position="290.503 203.085 0"/>
          <Point WireName="9:M1_m1" Position="176.281 198.377 0"/>
          <Point WireName="4:G3_g3" Position="559.039 345.559 0"/>
          <Point WireName="5:H3_l3" Position="451.85 344.743 0"/>
          <Point WireName="6:M3_m3" Position="173.239 335.073 0"/>
          <Point WireName="1:H5_h5" Position="490.397 480.65 0"/>
          <Point WireName="2:L5_i5" Position="265.784 470.547 0"/>
          <Point WireName="3:M5_m5" Position="173.042 463.373 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="290.503 203.085 0 1" PositionInProbeFrame="26.0414 25.1228 -0.307243 1"/>
          <MiddleWire PositionInImageFrame="451.85 344.743 0 1" PositionInProbeFrame="36.5825 12.7124 0.274813 1"/>
          <MiddleWire PositionInImageFrame="265.784 470.547 0 1" PositionInProbeFrame="46.0114 27.4556 0.331637 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.311938"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.623062"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.757895"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="10.5473 0.872057"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="2.30149 1.84915"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-3.55656 2.69807"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="11.0647 -3.47943"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="8.43969 1.06581"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-1.49459 5.1734"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="9.73275 0.581375"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="2.21903 1.61138"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="3.41129 -0.74614"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2581.97" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2581.968371"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="115" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="562.748 216.249 0"/>
          <Point WireName="8:L1_h1" Position="289.861 203.178 0"/>
          <Point WireName="9:M1_m1" Position="176.985 197.281 0"/>
          <Point WireName="4:G3_g3" Position="558.214 346.157 0"/>
          <Point WireName="5:H3_l3" Position="453.017 345.779 0"/>
          <Point WireName="6:M3_m3" Position="173.107 334.28 0"/>
          <Point WireName="1:H5_h5" Position="489.192 481.28 0"/>
          <Point WireName="2:L5_i5" Position="264.561 470.797 0"/>
          <Point WireName="3:M5_m5" Position="171.872 463.007 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="289.861 203.178 0 1" PositionInProbeFrame="26.2257 25.1045 -0.653207 1"/>
          <MiddleWire PositionInImageFrame="453.017 345.779 0 1" PositionInProbeFrame="36.7785 12.4832 0.0508958 1"/>
          <MiddleWire PositionInImageFrame="264.561 470.797 0 1" PositionInProbeFrame="46.1945 27.3653 -0.17842 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.6188"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.482897"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.263403"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="8.62137 -1.22478"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="3.55407 -0.647127"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-3.89109 -1.1713"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="9.14506 -5.54795"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="5.3295 -0.759121"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-2.71127 1.59689"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="7.38983 -1.48571"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="2.24588 -0.783207"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="1.1121 -3.90733"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2582.05" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2582.046400"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="116" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="561.991 215.502 0"/>
          <Point WireName="8:L1_h1" Position="288.533 200.944 0"/>
          <Point WireName="9:M1_m1" Position="176.35 196.657 0"/>
          <Point WireName="4:G3_g3" Position="557.743 345.983 0"/>
          <Point WireName="5:H3_l3" Position="452.817 344.789 0"/>
          <Point WireName="6:M3_m3" Position="172.548 334.056 0"/>
          <Point WireName="1:H5_h5" Position="488.242 480.24 0"/>
          <Point WireName="2:L5_i5" Position="263.42 468.981 0"/>
          <Point WireName="3:M5_m5" Position="171.62 460.557 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="288.533 200.944 0 1" PositionInProbeFrame="26.0128 25.5986 -0.596917 1"/>
          <MiddleWire PositionInImageFrame="452.817 344.789 0 1" PositionInProbeFrame="36.5638 12.8985 0.0837879 1"/>
          <MiddleWire PositionInImageFrame="263.42 468.981 0 1" PositionInProbeFrame="45.9832 27.8535 -0.105379 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.670121"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.876219"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.652061"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="13.3433 1.02029"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="8.00421 0.0397169"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="0.928805 1.07598"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="14.1322 -2.73081"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="10.5528 1.20731"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="2.16351 4.24228"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="11.8715 0.443195"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="6.79117 0.312624"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="6.27137 -3.48925"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2582.12" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2582.124886"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="117" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="561.871 215.004 0"/>
          <Point WireName="8:L1_h1" Position="288.073 200.493 0"/>
          <Point WireName="9:M1_m1" Position="178.313 196.174 0"/>
          <Point WireName="4:G3_g3" Position="557.742 345.698 0"/>
          <Point WireName="5:H3_l3" Position="454.266 344.232 0"/>
          <Point WireName="6:M3_m3" Position="174.743 334.099 0"/>
          <Point WireName="1:H5_h5" Position="487.775 480.303 0"/>
          <Point WireName="2:L5_i5" Position="264.503 468.43 0"/>
          <Point WireName="3:M5_m5" Position="178.416 461 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="288.073 200.493 0 1" PositionInProbeFrame="26.1711 25.6151 -0.574835 1"/>
          <MiddleWire PositionInImageFrame="454.266 344.232 0 1" PositionInProbeFrame="36.7489 12.728 -0.0366677 1"/>
          <MiddleWire PositionInImageFrame="264.503 468.43 0 1" PositionInProbeFrame="46.1558 28.0645 0.371383 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.664434"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.84799"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="1.15438"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="11.7153 -2.21755"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="7.62099 -2.53543"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="1.33949 -1.40852"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="12.8567 -5.7547"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="9.12407 -1.97066"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="3.0403 2.28617"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="10.3567 -2.10651"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="8.21497 -2.34202"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="11.9835 -5.04297"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2582.2" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2582.203029"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="118" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="563.963 214.24 0"/>
          <Point WireName="8:L1_h1" Position="288.209 199.41 0"/>
          <Point WireName="9:M1_m1" Position="179.733 194.231 0"/>
          <Point WireName="4:G3_g3" Position="559.756 345.449 0"/>
          <Point WireName="5:H3_l3" Position="456.037 343.799 0"/>
          <Point WireName="6:M3_m3" Position="176.061 332.082 0"/>
          <Point WireName="1:H5_h5" Position="489.776 480.019 0"/>
          <Point WireName="2:L5_i5" Position="265.439 467.429 0"/>
          <Point WireName="3:M5_m5" Position="174.778 459.595 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="288.209 199.41 0 1" PositionInProbeFrame="25.9928 25.4218 -0.497419 1"/>
          <MiddleWire PositionInImageFrame="456.037 343.799 0 1" PositionInProbeFrame="36.5118 12.381 -0.201162 1"/>
          <MiddleWire PositionInImageFrame="265.439 467.429 0 1" PositionInProbeFrame="45.9591 27.4342 -0.419993 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.496668"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.70883"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.395315"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="9.93734 0.515647"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="4.89972 -1.23274"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-1.04557 -1.45829"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.5014 -2.53365"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="5.48559 0.586378"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="0.0533817 2.13491"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="7.50076 0.784109"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="5.11317 -1.0814"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="3.54121 -4.61038"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2582.28" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2582.280686"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="119" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="564.21 211.632 0"/>
          <Point WireName="8:L1_h1" Position="290.787 198.434 0"/>
          <Point WireName="9:M1_m1" Position="180.802 192.85 0"/>
          <Point WireName="4:G3_g3" Position="560.743 341.794 0"/>
          <Point WireName="5:H3_l3" Position="455.943 341.27 0"/>
          <Point WireName="6:M3_m3" Position="176.512 330.026 0"/>
          <Point WireName="1:H5_h5" Position="491.805 477.675 0"/>
          <Point WireName="2:L5_i5" Position="266.37 466.386 0"/>
          <Point WireName="3:M5_m5" Position="174.712 459.357 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="290.787 198.434 0 1" PositionInProbeFrame="25.7697 25.1171 -0.594284 1"/>
          <MiddleWire PositionInImageFrame="455.943 341.27 0 1" PositionInProbeFrame="36.3014 12.3011 -0.158847 1"/>
          <MiddleWire PositionInImageFrame="266.37 466.386 0 1" PositionInProbeFrame="45.7391 27.2629 -0.314271 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.572048"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.615965"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.277461"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="8.14159 0.58108"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="4.3478 0.729028"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-2.03966 0.273136"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="9.58453 -3.50662"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="4.63419 0.911726"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-1.42022 3.19917"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="7.76024 1.20242"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="3.44026 0.857999"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="1.68946 -1.71998"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2582.36" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2582.359429"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="120" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="565.716 210.166 0"/>
          <Point WireName="8:L1_h1" Position="295.56 197.639 0"/>
          <Point WireName="9:M1_m1" Position="183.561 193.01 0"/>
          <Point WireName="4:G3_g3" Position="562.136 340.176 0"/>
          <Point WireName="5:H3_l3" Position="456.982 339.659 0"/>
          <Point WireName="6:M3_m3" Position="178.734 330.031 0"/>
          <Point WireName="1:H5_h5" Position="494.506 476.349 0"/>
          <Point WireName="2:L5_i5" Position="270.937 464.732 0"/>
          <Point WireName="3:M5_m5" Position="176.385 457.243 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="295.56 197.639 0 1" PositionInProbeFrame="25.5429 24.9102 -0.741661 1"/>
          <MiddleWire PositionInImageFrame="456.982 339.659 0 1" PositionInProbeFrame="36.0494 12.3033 -0.00162305 1"/>
          <MiddleWire PositionInImageFrame="270.937 464.732 0 1" PositionInProbeFrame="45.5094 26.9883 -0.630052 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.79551"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.665759"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.529703"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="9.3721 2.85153"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="7.52884 2.90442"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="0.467922 3.19495"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.4096 -1.4"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="6.65967 2.83763"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="0.258383 5.95431"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="9.60668 3.42765"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="6.1258 2.12925"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="2.52712 -1.09523"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2582.44" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2582.437229"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="121" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="568.646 209.048 0"/>
          <Point WireName="8:L1_h1" Position="297.779 195.327 0"/>
          <Point WireName="9:M1_m1" Position="185.956 191.003 0"/>
          <Point WireName="4:G3_g3" Position="563.945 338.824 0"/>
          <Point WireName="5:H3_l3" Position="456.291 337.425 0"/>
          <Point WireName="6:M3_m3" Position="180.948 328.41 0"/>
          <Point WireName="1:H5_h5" Position="495.5 473.561 0"/>
          <Point WireName="2:L5_i5" Position="273.602 461.95 0"/>
          <Point WireName="3:M5_m5" Position="177.389 454.863 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="297.779 195.327 0 1" PositionInProbeFrame="25.8651 24.7813 -0.276326 1"/>
          <MiddleWire PositionInImageFrame="456.291 337.425 0 1" PositionInProbeFrame="36.3673 12.3671 -0.0255347 1"/>
          <MiddleWire PositionInImageFrame="273.602 461.95 0 1" PositionInProbeFrame="45.8145 26.7384 -0.559405 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.471347"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.696478"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.554715"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="10.3069 -2.90582"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="5.21212 -3.5802"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="0.848744 -2.62989"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.4704 -7.37934"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="6.64397 -3.68082"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="0.704833 0.528399"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="9.09493 -3.83732"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="5.35132 -4.74"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="2.01086 -7.26778"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2582.52" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2582.515657"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="122" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="571.486 206.032 0"/>
          <Point WireName="8:L1_h1" Position="301.22 193.915 0"/>
          <Point WireName="9:M1_m1" Position="189.633 189.443 0"/>
          <Point WireName="4:G3_g3" Position="566.181 337.658 0"/>
          <Point WireName="5:H3_l3" Position="457.101 333.973 0"/>
          <Point WireName="6:M3_m3" Position="185.893 324.365 0"/>
          <Point WireName="1:H5_h5" Position="498.696 472.522 0"/>
          <Point WireName="2:L5_i5" Position="278.52 460.333 0"/>
          <Point WireName="3:M5_m5" Position="181.365 452.866 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="301.22 193.915 0 1" PositionInProbeFrame="25.4218 24.5453 -0.151395 1"/>
          <MiddleWire PositionInImageFrame="457.101 333.973 0 1" PositionInProbeFrame="35.8631 12.2738 -0.234559 1"/>
          <MiddleWire PositionInImageFrame="278.52 460.333 0 1" PositionInProbeFrame="45.3695 26.3488 -0.648567 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.369336"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.710218"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.508306"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="10.1973 0.976337"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="4.99028 0.978495"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="1.62217 1.45516"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="9.3695 -1.65888"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="4.94297 -0.559264"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="2.36035 2.11585"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="8.57518 1.78777"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="5.89647 -0.456295"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="2.30912 -3.64432"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2582.59" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2582.593371"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="123" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="573.851 203.464 0"/>
          <Point WireName="8:L1_h1" Position="309.51 190.871 0"/>
          <Point WireName="9:M1_m1" Position="194.933 186.79 0"/>
          <Point WireName="4:G3_g3" Position="571.982 333.401 0"/>
          <Point WireName="5:H3_l3" Position="459.31 330.563 0"/>
          <Point WireName="6:M3_m3" Position="190.963 323.349 0"/>
          <Point WireName="1:H5_h5" Position="502.109 470.42 0"/>
          <Point WireName="2:L5_i5" Position="285.255 457.618 0"/>
          <Point WireName="3:M5_m5" Position="187.882 450.709 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="309.51 190.871 0 1" PositionInProbeFrame="25.4053 24.1868 -0.145633 1"/>
          <MiddleWire PositionInImageFrame="459.31 330.563 0 1" PositionInProbeFrame="35.8454 12.4981 -0.117349 1"/>
          <MiddleWire PositionInImageFrame="285.255 457.618 0 1" PositionInProbeFrame="45.3599 26.2311 -0.252158 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.672509"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.062"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.784969"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="11.8859 -1.56235"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="8.83638 -1.87148"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="6.21656 -0.689892"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="14.6551 -5.87149"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="10.7109 -3.59875"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="6.88472 1.62283"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="11.6292 -0.175518"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="9.30757 -2.89129"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="8.44171 -5.26427"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2582.67" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2582.671457"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="124" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="576.491 200.808 0"/>
          <Point WireName="8:L1_h1" Position="313.555 189.643 0"/>
          <Point WireName="9:M1_m1" Position="200.964 186.072 0"/>
          <Point WireName="4:G3_g3" Position="575.674 331.041 0"/>
          <Point WireName="5:H3_l3" Position="460.735 328.756 0"/>
          <Point WireName="6:M3_m3" Position="196.596 322.406 0"/>
          <Point WireName="1:H5_h5" Position="505.216 466.832 0"/>
          <Point WireName="2:L5_i5" Position="290.621 456.237 0"/>
          <Point WireName="3:M5_m5" Position="193.59 450.116 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="313.555 189.643 0 1" PositionInProbeFrame="25.3808 23.7151 -0.0065522 1"/>
          <MiddleWire PositionInImageFrame="460.735 328.756 0 1" PositionInProbeFrame="35.7724 12.1548 -0.576024 1"/>
          <MiddleWire PositionInImageFrame="290.621 456.237 0 1" PositionInProbeFrame="45.3311 25.6157 -0.362547 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.53541"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.11476"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.653884"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="7.68081 -3.4932"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="6.20266 -2.77269"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="5.41974 -1.26139"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="11.3245 -7.51531"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="4.98285 -4.863"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="5.51256 0.817778"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="7.53835 -3.151"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="7.60254 -3.98724"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="6.96725 -5.72653"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2582.75" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2582.749543"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="125" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="582.241 199.637 0"/>
          <Point WireName="8:L1_h1" Position="319.703 189.498 0"/>
          <Point WireName="9:M1_m1" Position="205.322 185.877 0"/>
          <Point WireName="4:G3_g3" Position="581.287 330.003 0"/>
          <Point WireName="5:H3_l3" Position="465.745 328.548 0"/>
          <Point WireName="6:M3_m3" Position="201.292 323.073 0"/>
          <Point WireName="1:H5_h5" Position="511.484 466.018 0"/>
          <Point WireName="2:L5_i5" Position="296.38 456.253 0"/>
          <Point WireName="3:M5_m5" Position="197.681 449.855 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="319.703 189.498 0 1" PositionInProbeFrame="25.0434 23.1244 0.0689608 1"/>
          <MiddleWire PositionInImageFrame="465.745 328.548 0 1" PositionInProbeFrame="35.4075 11.6723 -0.282319 1"/>
          <MiddleWire PositionInImageFrame="296.38 456.253 0 1" PositionInProbeFrame="44.9988 25.0003 -0.238208 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.41318"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.824805"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.417328"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="7.41863 0.715574"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="4.62162 1.581"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="3.79156 2.77069"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.5812 -3.17875"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="5.71266 0.0559417"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="3.8783 5.7071"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="7.11006 1.21197"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="5.18697 0.478803"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="4.38407 -1.77166"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2582.83" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2582.827971"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="126" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="585.234 198.554 0"/>
          <Point WireName="8:L1_h1" Position="322.253 188.857 0"/>
          <Point WireName="9:M1_m1" Position="205.901 185.35 0"/>
          <Point WireName="4:G3_g3" Position="584.691 328.922 0"/>
          <Point WireName="5:H3_l3" Position="467.137 327.83 0"/>
          <Point WireName="6:M3_m3" Position="202.281 323.76 0"/>
          <Point WireName="1:H5_h5" Position="514.394 465.597 0"/>
          <Point WireName="2:L5_i5" Position="299.087 455.578 0"/>
          <Point WireName="3:M5_m5" Position="198.475 449.531 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="322.253 188.857 0 1" PositionInProbeFrame="25.1098 22.8717 -0.119538 1"/>
          <MiddleWire PositionInImageFrame="467.137 327.83 0 1" PositionInProbeFrame="35.4607 11.611 -0.447668 1"/>
          <MiddleWire PositionInImageFrame="299.087 455.578 0 1" PositionInProbeFrame="45.0634 24.7352 -0.50525 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.379908"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.970756"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.471921"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="8.52052 -1.14617"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="5.25536 -0.0338827"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="2.47547 1.18558"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="12.0192 -5.04432"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="5.35455 -1.52049"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="2.89724 5.33073"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="7.979 -0.0457989"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="5.9071 -1.18988"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="3.13348 -3.164"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2582.91" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2582.905629"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="127" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="587.07 198.807 0"/>
          <Point WireName="8:L1_h1" Position="327.077 190.932 0"/>
          <Point WireName="9:M1_m1" Position="209.264 187.311 0"/>
          <Point WireName="4:G3_g3" Position="585.074 329.362 0"/>
          <Point WireName="5:H3_l3" Position="467.421 328.574 0"/>
          <Point WireName="6:M3_m3" Position="205.87 325.412 0"/>
          <Point WireName="1:H5_h5" Position="516.015 464.94 0"/>
          <Point WireName="2:L5_i5" Position="303.923 456.345 0"/>
          <Point WireName="3:M5_m5" Position="201.15 451.186 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="327.077 190.932 0 1" PositionInProbeFrame="24.8968 22.4356 -0.256878 1"/>
          <MiddleWire PositionInImageFrame="467.421 328.574 0 1" PositionInProbeFrame="35.2418 11.4129 -0.40691 1"/>
          <MiddleWire PositionInImageFrame="303.923 456.345 0 1" PositionInProbeFrame="44.8444 24.2446 -0.823834 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.557354"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.835602"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.692229"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="6.88519 2.08237"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="5.60827 4.82354"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="2.36581 5.90365"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="8.87345 -1.62394"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="3.39548 2.19115"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="2.9569 9.74375"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="6.0132 2.24611"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="6.25192 2.36397"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="2.22077 1.25679"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2582.98" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2582.984000"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="128" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="591.367 200.672 0"/>
          <Point WireName="8:L1_h1" Position="328.993 192.05 0"/>
          <Point WireName="9:M1_m1" Position="209.313 187.365 0"/>
          <Point WireName="4:G3_g3" Position="587.681 331.051 0"/>
          <Point WireName="5:H3_l3" Position="466.906 330.186 0"/>
          <Point WireName="6:M3_m3" Position="206.041 325.151 0"/>
          <Point WireName="1:H5_h5" Position="518.532 466.193 0"/>
          <Point WireName="2:L5_i5" Position="305.838 457.05 0"/>
          <Point WireName="3:M5_m5" Position="203.086 451.334 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="328.993 192.05 0 1" PositionInProbeFrame="25.3063 22.2548 0.0846321 1"/>
          <MiddleWire PositionInImageFrame="466.906 330.186 0 1" PositionInProbeFrame="35.6342 11.458 -0.348279 1"/>
          <MiddleWire PositionInImageFrame="305.838 457.05 0 1" PositionInProbeFrame="45.2575 24.1279 -0.335648 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.277136"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.77607"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.369839"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="9.41238 -1.39055"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="3.08977 0.524541"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="0.645727 0.664129"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="9.72332 -5.26856"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="3.82889 -1.40587"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="1.37127 4.19374"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="6.78653 -1.82313"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="4.33911 -2.31387"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="2.41286 -3.88093"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2583.06" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2583.061829"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="129" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="590.916 200.576 0"/>
          <Point WireName="8:L1_h1" Position="330.768 191.644 0"/>
          <Point WireName="9:M1_m1" Position="208.394 187.452 0"/>
          <Point WireName="4:G3_g3" Position="587.452 330.719 0"/>
          <Point WireName="5:H3_l3" Position="465.757 329.535 0"/>
          <Point WireName="6:M3_m3" Position="205.131 324.037 0"/>
          <Point WireName="1:H5_h5" Position="518.286 465.785 0"/>
          <Point WireName="2:L5_i5" Position="306.455 457.015 0"/>
          <Point WireName="3:M5_m5" Position="202.096 451.777 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="330.768 191.644 0 1" PositionInProbeFrame="25.2941 22.0941 -0.0119209 1"/>
          <MiddleWire PositionInImageFrame="465.757 329.535 0 1" PositionInProbeFrame="35.612 11.542 -0.157538 1"/>
          <MiddleWire PositionInImageFrame="306.455 457.015 0 1" PositionInProbeFrame="45.2493 24.0349 -0.326113 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.261144"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.655759"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.329411"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="9.43934 -0.935522"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="3.50535 0.240134"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="0.218525 0.783286"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="9.81426 -5.05682"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="4.89277 -1.59809"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="0.794263 3.10384"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="6.70315 -1.7814"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="3.76305 -2.24495"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="1.59737 -3.41951"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2583.14" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2583.140571"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="130" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="590.749 200.692 0"/>
          <Point WireName="8:L1_h1" Position="334.177 191.969 0"/>
          <Point WireName="9:M1_m1" Position="210.375 188.078 0"/>
          <Point WireName="4:G3_g3" Position="587.6 331.026 0"/>
          <Point WireName="5:H3_l3" Position="466.053 329.592 0"/>
          <Point WireName="6:M3_m3" Position="207.162 323.28 0"/>
          <Point WireName="1:H5_h5" Position="519.391 465.971 0"/>
          <Point WireName="2:L5_i5" Position="309.422 457.735 0"/>
          <Point WireName="3:M5_m5" Position="203.69 452.435 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="334.177 191.969 0 1" PositionInProbeFrame="25.3053 21.9265 -0.370235 1"/>
          <MiddleWire PositionInImageFrame="466.053 329.592 0 1" PositionInProbeFrame="35.6478 11.5998 -0.297739 1"/>
          <MiddleWire PositionInImageFrame="309.422 457.735 0 1" PositionInProbeFrame="45.2556 23.9517 -0.674645 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.556893"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.805934"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.638052"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="9.31742 -1.66703"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="7.12149 0.298236"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="2.23204 1.40403"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.2541 -5.58719"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="5.04506 -2.13282"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="3.10421 2.352"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="8.34541 -2.282"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="7.37107 -1.7366"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="3.71839 -2.74749"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2583.22" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2583.218214"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="131" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="591.387 200.438 0"/>
          <Point WireName="8:L1_h1" Position="334.836 191.783 0"/>
          <Point WireName="9:M1_m1" Position="209.401 187.932 0"/>
          <Point WireName="4:G3_g3" Position="588.953 330.658 0"/>
          <Point WireName="5:H3_l3" Position="465.258 329.384 0"/>
          <Point WireName="6:M3_m3" Position="205.889 322.927 0"/>
          <Point WireName="1:H5_h5" Position="521.052 465.725 0"/>
          <Point WireName="2:L5_i5" Position="309.42 457.745 0"/>
          <Point WireName="3:M5_m5" Position="202.622 451.78 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="334.836 191.783 0 1" PositionInProbeFrame="25.0353 21.7346 -0.16956 1"/>
          <MiddleWire PositionInImageFrame="465.258 329.384 0 1" PositionInProbeFrame="35.3239 11.5496 -0.114942 1"/>
          <MiddleWire PositionInImageFrame="309.42 457.745 0 1" PositionInProbeFrame="44.9983 23.7436 -0.312907 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.424506"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.62221"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.270735"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="8.57907 3.08802"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="4.16078 3.77401"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-0.0657933 4.41377"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="9.66041 -0.964034"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="4.70878 2.16116"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-0.063449 5.13619"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="7.49769 2.13546"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="3.07333 1.83212"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="0.184058 -0.282564"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2583.3" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2583.296314"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="132" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="590.231 200.068 0"/>
          <Point WireName="8:L1_h1" Position="335.99 190.355 0"/>
          <Point WireName="9:M1_m1" Position="210.094 186.326 0"/>
          <Point WireName="4:G3_g3" Position="587.972 329.737 0"/>
          <Point WireName="5:H3_l3" Position="462.972 327.943 0"/>
          <Point WireName="6:M3_m3" Position="207.186 321.535 0"/>
          <Point WireName="1:H5_h5" Position="520.248 464.672 0"/>
          <Point WireName="2:L5_i5" Position="311.325 456.293 0"/>
          <Point WireName="3:M5_m5" Position="203.022 450.385 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="335.99 190.355 0 1" PositionInProbeFrame="25.3548 21.8194 -0.304446 1"/>
          <MiddleWire PositionInImageFrame="462.972 327.943 0 1" PositionInProbeFrame="35.6658 11.9135 -0.438839 1"/>
          <MiddleWire PositionInImageFrame="311.325 456.293 0 1" PositionInProbeFrame="45.3032 23.8308 -0.690534 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.55708"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.972054"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.718407"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="9.5527 -2.58518"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="7.18347 -1.97083"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="2.72439 -1.02101"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="11.2544 -7.1727"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="5.03426 -4.09692"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="3.77721 -0.070045"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="9.7098 -3.94493"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="7.84277 -3.83463"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="3.57456 -5.4771"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2583.37" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2583.374329"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="133" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="592.028 197.152 0"/>
          <Point WireName="8:L1_h1" Position="339.114 188.937 0"/>
          <Point WireName="9:M1_m1" Position="211.319 184.569 0"/>
          <Point WireName="4:G3_g3" Position="589.034 328.527 0"/>
          <Point WireName="5:H3_l3" Position="462.082 325.74 0"/>
          <Point WireName="6:M3_m3" Position="208.751 320.553 0"/>
          <Point WireName="1:H5_h5" Position="522.135 463.309 0"/>
          <Point WireName="2:L5_i5" Position="315.542 454.903 0"/>
          <Point WireName="3:M5_m5" Position="205.139 448.686 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="339.114 188.937 0 1" PositionInProbeFrame="25.2196 21.5464 -0.119786 1"/>
          <MiddleWire PositionInImageFrame="462.082 325.74 0 1" PositionInProbeFrame="35.4984 11.9229 -0.30736 1"/>
          <MiddleWire PositionInImageFrame="315.542 454.903 0 1" PositionInProbeFrame="45.1654 23.4776 -0.706015 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.434238"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.845462"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.714743"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="9.61856 -2.96966"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="5.79455 -1.55121"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="2.23587 -1.11489"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.323 -5.86503"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="5.06966 -3.94558"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="3.3663 0.598869"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="9.34436 -2.94678"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="7.79143 -3.42326"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="3.45338 -5.53791"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2583.45" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2583.452786"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="134" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="594.434 196.038 0"/>
          <Point WireName="8:L1_h1" Position="344.705 187.146 0"/>
          <Point WireName="9:M1_m1" Position="213.93 184.16 0"/>
          <Point WireName="4:G3_g3" Position="591.432 326.578 0"/>
          <Point WireName="5:H3_l3" Position="461.835 324.658 0"/>
          <Point WireName="6:M3_m3" Position="211.541 319.224 0"/>
          <Point WireName="1:H5_h5" Position="523.263 461.747 0"/>
          <Point WireName="2:L5_i5" Position="319.333 453.896 0"/>
          <Point WireName="3:M5_m5" Position="207.553 448.001 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="344.705 187.146 0 1" PositionInProbeFrame="24.8871 21.174 -0.328873 1"/>
          <MiddleWire PositionInImageFrame="461.835 324.658 0 1" PositionInProbeFrame="35.1388 11.9888 -0.480532 1"/>
          <MiddleWire PositionInImageFrame="319.333 453.896 0 1" PositionInProbeFrame="44.8382 23.166 -0.786111 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.613224"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.949381"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.737056"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="10.3432 0.800074"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="8.13581 1.02908"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="3.18992 2.68075"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.827 -2.93139"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="4.55027 -0.306848"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="4.28711 3.47311"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="8.3689 0.259688"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="8.12047 -0.0855159"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="3.7851 -2.02167"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2583.53" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2583.530443"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="135" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="596.429 194.482 0"/>
          <Point WireName="8:L1_h1" Position="347.4 185.346 0"/>
          <Point WireName="9:M1_m1" Position="215.954 183.158 0"/>
          <Point WireName="4:G3_g3" Position="593.972 325.181 0"/>
          <Point WireName="5:H3_l3" Position="462.961 323.303 0"/>
          <Point WireName="6:M3_m3" Position="213.481 317.423 0"/>
          <Point WireName="1:H5_h5" Position="525.306 460.136 0"/>
          <Point WireName="2:L5_i5" Position="321.96 452.539 0"/>
          <Point WireName="3:M5_m5" Position="210.525 446.291 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="347.4 185.346 0 1" PositionInProbeFrame="24.9338 20.6807 -0.296171 1"/>
          <MiddleWire PositionInImageFrame="462.961 323.303 0 1" PositionInProbeFrame="35.1705 11.6338 -0.565924 1"/>
          <MiddleWire PositionInImageFrame="321.96 452.539 0 1" PositionInProbeFrame="44.8893 22.7103 -0.641116 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.429712"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.86604"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.518298"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="6.80704 -1.20187"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="4.5292 -1.43586"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-0.290004 0.944158"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="7.73443 -4.77757"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.644404 -2.18486"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="0.621333 0.935054"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="4.68253 -1.85211"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="4.40464 -2.1236"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="1.04947 -4.47218"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2583.61" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2583.609000"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="136" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="597.739 192.563 0"/>
          <Point WireName="8:L1_h1" Position="350.871 184.444 0"/>
          <Point WireName="9:M1_m1" Position="216.834 183.792 0"/>
          <Point WireName="4:G3_g3" Position="595.592 323.819 0"/>
          <Point WireName="5:H3_l3" Position="463.605 321.468 0"/>
          <Point WireName="6:M3_m3" Position="214.257 316.881 0"/>
          <Point WireName="1:H5_h5" Position="527.671 458.444 0"/>
          <Point WireName="2:L5_i5" Position="324.822 451.32 0"/>
          <Point WireName="3:M5_m5" Position="211.455 445.845 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="350.871 184.444 0 1" PositionInProbeFrame="24.7398 20.7037 -0.334067 1"/>
          <MiddleWire PositionInImageFrame="463.605 321.468 0 1" PositionInProbeFrame="34.969 11.8916 -0.294718 1"/>
          <MiddleWire PositionInImageFrame="324.822 451.32 0 1" PositionInProbeFrame="44.6996 22.7873 -0.573926 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.638997"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.873424"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.633312"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="10.8037 -0.0610945"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="8.54988 0.260044"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="3.27594 4.05054"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="11.8718 -3.08159"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="6.21793 -1.07309"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="3.91291 2.86377"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="9.39489 -0.585496"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="7.9226 -0.76148"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="4.32607 -2.44877"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2583.69" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2583.687114"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="137" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="598.986 191.689 0"/>
          <Point WireName="8:L1_h1" Position="355.157 184.284 0"/>
          <Point WireName="9:M1_m1" Position="218.331 183.052 0"/>
          <Point WireName="4:G3_g3" Position="596.733 323.114 0"/>
          <Point WireName="5:H3_l3" Position="464.274 320.97 0"/>
          <Point WireName="6:M3_m3" Position="215.713 316.268 0"/>
          <Point WireName="1:H5_h5" Position="529.454 457.882 0"/>
          <Point WireName="2:L5_i5" Position="328.545 450.883 0"/>
          <Point WireName="3:M5_m5" Position="214.398 446.36 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="355.157 184.284 0 1" PositionInProbeFrame="24.8745 20.2531 -0.563952 1"/>
          <MiddleWire PositionInImageFrame="464.274 320.97 0 1" PositionInProbeFrame="35.1204 11.7317 -0.130745 1"/>
          <MiddleWire PositionInImageFrame="328.545 450.883 0 1" PositionInProbeFrame="44.8361 22.4971 -0.602895 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.768819"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.740586"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.697332"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="9.35591 -3.07071"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="8.76603 -1.8111"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="2.05179 1.59237"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.4587 -5.91744"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="5.90915 -3.50411"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="2.79 0.536887"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="8.76021 -3.20349"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="8.21688 -3.06507"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="4.8302 -3.64219"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2583.77" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2583.765686"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="138" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="600.651 192.008 0"/>
          <Point WireName="8:L1_h1" Position="359.486 183.521 0"/>
          <Point WireName="9:M1_m1" Position="221.047 182.465 0"/>
          <Point WireName="4:G3_g3" Position="598.459 322.796 0"/>
          <Point WireName="5:H3_l3" Position="463.804 321.149 0"/>
          <Point WireName="6:M3_m3" Position="219.682 317.157 0"/>
          <Point WireName="1:H5_h5" Position="531.548 458.383 0"/>
          <Point WireName="2:L5_i5" Position="333.669 450.867 0"/>
          <Point WireName="3:M5_m5" Position="215.929 446.675 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="359.486 183.521 0 1" PositionInProbeFrame="24.822 19.855 -0.461267 1"/>
          <MiddleWire PositionInImageFrame="463.804 321.149 0 1" PositionInProbeFrame="35.0439 11.7135 -0.161541 1"/>
          <MiddleWire PositionInImageFrame="333.669 450.867 0 1" PositionInProbeFrame="44.7739 21.9622 -0.889286 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.664806"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.682078"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.838766"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="8.00031 -1.68836"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="7.5692 -1.87489"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="1.74966 1.64153"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="9.04236 -5.17338"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="5.03202 -2.31537"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="3.61708 2.06071"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="7.58931 -1.71338"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="8.14932 -2.38761"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="3.09776 -2.69422"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2583.84" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2583.843329"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="139" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="602.051 191.947 0"/>
          <Point WireName="8:L1_h1" Position="361.435 184.752 0"/>
          <Point WireName="9:M1_m1" Position="221.614 183.604 0"/>
          <Point WireName="4:G3_g3" Position="600.4 322.952 0"/>
          <Point WireName="5:H3_l3" Position="461.349 321.975 0"/>
          <Point WireName="6:M3_m3" Position="220.17 319.617 0"/>
          <Point WireName="1:H5_h5" Position="532.12 459.389 0"/>
          <Point WireName="2:L5_i5" Position="335.687 452.798 0"/>
          <Point WireName="3:M5_m5" Position="216.355 447.601 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="361.435 184.752 0 1" PositionInProbeFrame="24.8822 19.4989 -0.0904534 1"/>
          <MiddleWire PositionInImageFrame="461.349 321.975 0 1" PositionInProbeFrame="35.0659 11.7279 -0.265132 1"/>
          <MiddleWire PositionInImageFrame="335.687 452.798 0 1" PositionInProbeFrame="44.8325 21.5368 -0.671183 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.253733"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.598998"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.53509"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="5.94948 -2.00841"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="2.74638 -1.38666"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-1.10889 1.94202"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="7.3414 -5.28301"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.10823 -1.85461"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="0.489526 3.6753"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="4.33423 -1.07723"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="3.82887 -1.21673"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-0.283164 -2.61984"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2583.92" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2583.921529"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="140" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="603.514 192.574 0"/>
          <Point WireName="8:L1_h1" Position="361.981 185.571 0"/>
          <Point WireName="9:M1_m1" Position="220.965 184.496 0"/>
          <Point WireName="4:G3_g3" Position="603.106 323.707 0"/>
          <Point WireName="5:H3_l3" Position="459.726 322.514 0"/>
          <Point WireName="6:M3_m3" Position="219.372 320.117 0"/>
          <Point WireName="1:H5_h5" Position="533.372 460.311 0"/>
          <Point WireName="2:L5_i5" Position="336.981 454.034 0"/>
          <Point WireName="3:M5_m5" Position="215.723 448 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="361.981 185.571 0 1" PositionInProbeFrame="25.1427 19.6837 0.0737071 1"/>
          <MiddleWire PositionInImageFrame="459.726 322.514 0 1" PositionInProbeFrame="35.3115 12.1879 -0.516405 1"/>
          <MiddleWire PositionInImageFrame="336.981 454.034 0 1" PositionInProbeFrame="45.086 21.6726 -0.690194 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.461674"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.04512"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.68502"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="10.1048 -4.98677"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="4.51041 -4.00084"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="0.928536 -0.42169"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="12.8453 -8.12929"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="4.75526 -4.74025"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="2.48485 0.924467"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="8.48906 -3.69263"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="6.87491 -3.37372"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="1.9844 -5.46741"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2584" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2583.999457"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="141" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="602.726 192.614 0"/>
          <Point WireName="8:L1_h1" Position="362.141 184 0"/>
          <Point WireName="9:M1_m1" Position="221.117 181.797 0"/>
          <Point WireName="4:G3_g3" Position="602.549 323.671 0"/>
          <Point WireName="5:H3_l3" Position="457.981 321.378 0"/>
          <Point WireName="6:M3_m3" Position="219.823 317.64 0"/>
          <Point WireName="1:H5_h5" Position="532.124 460.153 0"/>
          <Point WireName="2:L5_i5" Position="336.614 451.831 0"/>
          <Point WireName="3:M5_m5" Position="215.604 445.441 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="362.141 184 0 1" PositionInProbeFrame="24.8139 19.55 0.485421 1"/>
          <MiddleWire PositionInImageFrame="457.981 321.378 0 1" PositionInProbeFrame="34.9643 12.1888 -0.275956 1"/>
          <MiddleWire PositionInImageFrame="336.614 451.831 0 1" PositionInProbeFrame="44.761 21.5281 -0.231643 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.447196"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.73137"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.207998"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="7.91525 -0.0192791"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="0.42957 -1.05852"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-0.311838 1.29649"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.7333 -3.23707"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="4.4689 -1.03613"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="1.38862 2.86474"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.53378 0.992009"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="2.53876 -1.07393"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="0.165972 -3.60912"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2584.08" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2584.077829"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="142" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="602.935 190.237 0"/>
          <Point WireName="8:L1_h1" Position="362.795 182.345 0"/>
          <Point WireName="9:M1_m1" Position="222.162 180.59 0"/>
          <Point WireName="4:G3_g3" Position="602.49 321.391 0"/>
          <Point WireName="5:H3_l3" Position="458.676 319.799 0"/>
          <Point WireName="6:M3_m3" Position="220.018 316.111 0"/>
          <Point WireName="1:H5_h5" Position="533.398 458.259 0"/>
          <Point WireName="2:L5_i5" Position="336.797 450.705 0"/>
          <Point WireName="3:M5_m5" Position="216.438 444.124 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="362.795 182.345 0 1" PositionInProbeFrame="24.9618 19.4408 0.110259 1"/>
          <MiddleWire PositionInImageFrame="458.676 319.799 0 1" PositionInProbeFrame="35.1241 12.0358 -0.591868 1"/>
          <MiddleWire PositionInImageFrame="336.797 450.705 0 1" PositionInProbeFrame="44.9091 21.5031 -0.498219 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.398198"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.965031"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.49549"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="6.75489 -4.90317"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="2.11298 -4.80934"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-0.643809 -1.88887"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="9.46166 -8.02699"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.31106 -5.01854"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="0.36382 -0.646243"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.75099 -3.32659"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="3.68315 -4.28473"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-0.0633506 -6.91056"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2584.16" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2584.155514"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="143" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="603.801 188.579 0"/>
          <Point WireName="8:L1_h1" Position="362.33 179.972 0"/>
          <Point WireName="9:M1_m1" Position="221.56 177.244 0"/>
          <Point WireName="4:G3_g3" Position="603.151 319.756 0"/>
          <Point WireName="5:H3_l3" Position="460.092 317.803 0"/>
          <Point WireName="6:M3_m3" Position="219.37 313.131 0"/>
          <Point WireName="1:H5_h5" Position="533.908 456.119 0"/>
          <Point WireName="2:L5_i5" Position="335.048 447.842 0"/>
          <Point WireName="3:M5_m5" Position="215.454 441.49 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="362.33 179.972 0 1" PositionInProbeFrame="24.6445 19.5965 0.421503 1"/>
          <MiddleWire PositionInImageFrame="460.092 317.803 0 1" PositionInProbeFrame="34.8159 12.0644 -0.134922 1"/>
          <MiddleWire PositionInImageFrame="335.048 447.842 0 1" PositionInProbeFrame="44.5966 21.7393 -0.0212648 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.475243"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.716566"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.358651"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="9.11384 -2.17598"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="1.58982 -2.80929"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="0.229834 -0.785247"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="11.6491 -5.28418"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="5.87833 -2.55792"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="1.22445 0.816701"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="7.81664 -1.08519"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="2.56876 -2.76263"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="0.494146 -5.10894"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2584.23" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2584.233914"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="144" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="602.913 186.489 0"/>
          <Point WireName="8:L1_h1" Position="363.996 178.051 0"/>
          <Point WireName="9:M1_m1" Position="220.805 176.058 0"/>
          <Point WireName="4:G3_g3" Position="602.225 317.644 0"/>
          <Point WireName="5:H3_l3" Position="457.813 314.899 0"/>
          <Point WireName="6:M3_m3" Position="218.87 312.473 0"/>
          <Point WireName="1:H5_h5" Position="532.527 453.906 0"/>
          <Point WireName="2:L5_i5" Position="336.177 446.196 0"/>
          <Point WireName="3:M5_m5" Position="215.314 440.416 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="363.996 178.051 0 1" PositionInProbeFrame="24.2385 19.3349 -0.316027 1"/>
          <MiddleWire PositionInImageFrame="457.813 314.899 0 1" PositionInProbeFrame="34.4031 12.1138 -0.772732 1"/>
          <MiddleWire PositionInImageFrame="336.177 446.196 0 1" PositionInProbeFrame="44.1895 21.5268 -0.804043 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.466427"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.06853"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.675291"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="7.50659 0.911236"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="4.77503 0.442259"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-1.23939 3.07818"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="9.95694 -2.23492"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.320348 -0.431657"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-0.0348016 5.19268"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.62547 1.82579"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="4.88454 0.716026"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-0.452996 -1.16557"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2584.31" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2584.312057"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="145" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="603.676 186.54 0"/>
          <Point WireName="8:L1_h1" Position="368.554 177.879 0"/>
          <Point WireName="9:M1_m1" Position="223.299 176.175 0"/>
          <Point WireName="4:G3_g3" Position="603.159 317.385 0"/>
          <Point WireName="5:H3_l3" Position="459.686 315.315 0"/>
          <Point WireName="6:M3_m3" Position="221.375 311.848 0"/>
          <Point WireName="1:H5_h5" Position="533.299 453.875 0"/>
          <Point WireName="2:L5_i5" Position="339.796 446.548 0"/>
          <Point WireName="3:M5_m5" Position="218.059 440.735 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="368.554 177.879 0 1" PositionInProbeFrame="24.2754 19.219 -0.215845 1"/>
          <MiddleWire PositionInImageFrame="459.686 315.315 0 1" PositionInProbeFrame="34.4695 12.209 -0.207749 1"/>
          <MiddleWire PositionInImageFrame="339.796 446.548 0 1" PositionInProbeFrame="44.2236 21.5346 -0.612768 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.536485"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.827811"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.645815"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="9.45581 0.108849"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="7.25237 -0.193638"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="2.43006 3.1422"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="12.3156 -3.33751"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="6.80752 -0.456446"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="3.88346 4.52411"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="8.05796 1.09423"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="7.65651 0.697076"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="3.94445 -0.879965"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2584.39" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2584.390543"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="146" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="604.516 186.557 0"/>
          <Point WireName="8:L1_h1" Position="368.555 176.617 0"/>
          <Point WireName="9:M1_m1" Position="223.344 174.292 0"/>
          <Point WireName="4:G3_g3" Position="604.145 317.137 0"/>
          <Point WireName="5:H3_l3" Position="458.508 314.693 0"/>
          <Point WireName="6:M3_m3" Position="221.424 310.117 0"/>
          <Point WireName="1:H5_h5" Position="533.258 453.878 0"/>
          <Point WireName="2:L5_i5" Position="339.729 445.306 0"/>
          <Point WireName="3:M5_m5" Position="218.298 439.564 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="368.555 176.617 0 1" PositionInProbeFrame="24.5475 19.0832 0.222692 1"/>
          <MiddleWire PositionInImageFrame="458.508 314.693 0 1" PositionInProbeFrame="34.7196 12.1768 -0.140375 1"/>
          <MiddleWire PositionInImageFrame="339.729 445.306 0 1" PositionInProbeFrame="44.4962 21.3767 -0.212694 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.474662"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.751227"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.413393"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="8.17716 -3.1863"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="2.78408 -4.96541"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="0.369573 -2.2364"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="11.116 -6.90688"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="5.64464 -4.38978"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="1.76029 -0.711454"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.76645 -2.26383"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="3.70301 -4.05932"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="1.94422 -5.56491"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2584.47" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2584.468214"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="147" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="604.116 185.387 0"/>
          <Point WireName="8:L1_h1" Position="367.441 176.943 0"/>
          <Point WireName="9:M1_m1" Position="222.199 175.135 0"/>
          <Point WireName="4:G3_g3" Position="603.791 316.017 0"/>
          <Point WireName="5:H3_l3" Position="457.225 314.411 0"/>
          <Point WireName="6:M3_m3" Position="220.697 311.279 0"/>
          <Point WireName="1:H5_h5" Position="532.254 453.422 0"/>
          <Point WireName="2:L5_i5" Position="338.249 445.739 0"/>
          <Point WireName="3:M5_m5" Position="217.267 439.981 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="367.441 176.943 0 1" PositionInProbeFrame="24.1578 19.1746 0.133923 1"/>
          <MiddleWire PositionInImageFrame="457.225 314.411 0 1" PositionInProbeFrame="34.3216 12.3092 -0.380928 1"/>
          <MiddleWire PositionInImageFrame="338.249 445.739 0 1" PositionInProbeFrame="44.1083 21.4855 -0.26033 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.281057"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.847066"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.311422"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="8.70145 0.836044"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="3.3773 0.567516"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="0.140673 3.77727"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="11.6878 -2.8369"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="4.54123 0.484272"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="1.95038 5.61873"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.68791 2.46396"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="3.81338 1.57063"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="1.83155 0.0173583"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2584.55" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2584.546243"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="148" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="604.617 186.295 0"/>
          <Point WireName="8:L1_h1" Position="368.459 177.076 0"/>
          <Point WireName="9:M1_m1" Position="222.48 175.878 0"/>
          <Point WireName="4:G3_g3" Position="604.529 316.699 0"/>
          <Point WireName="5:H3_l3" Position="459.467 314.683 0"/>
          <Point WireName="6:M3_m3" Position="220.51 311.473 0"/>
          <Point WireName="1:H5_h5" Position="533.76 453.851 0"/>
          <Point WireName="2:L5_i5" Position="338.812 446.045 0"/>
          <Point WireName="3:M5_m5" Position="216.992 439.994 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="368.459 177.076 0 1" PositionInProbeFrame="24.3867 18.9589 0.0613574 1"/>
          <MiddleWire PositionInImageFrame="459.467 314.683 0 1" PositionInProbeFrame="34.5884 12.0296 -0.0783633 1"/>
          <MiddleWire PositionInImageFrame="338.812 446.045 0 1" PositionInProbeFrame="44.3325 21.3595 -0.300329 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.23975"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.620638"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.254968"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="7.16185 -2.03248"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="2.18888 -2.42243"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-1.64777 1.80912"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.7137 -5.92608"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="5.1291 -2.61556"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="0.0226661 3.10565"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.80644 -0.696457"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="3.00486 -1.16381"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="0.144121 -2.67123"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2584.62" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2584.624171"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="149" SegmentationStatus="Failed"/>
      <Frame Index="150" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="602.911 187.137 0"/>
          <Point WireName="8:L1_h1" Position="363.5 178 0"/>
          <Point WireName="9:M1_m1" Position="222.772 176.187 0"/>
          <Point WireName="4:G3_g3" Position="601.993 318.372 0"/>
          <Point WireName="5:H3_l3" Position="459.102 315.529 0"/>
          <Point WireName="6:M3_m3" Position="219.877 311.431 0"/>
          <Point WireName="1:H5_h5" Position="531.39 454.473 0"/>
          <Point WireName="2:L5_i5" Position="335.089 446.311 0"/>
          <Point WireName="3:M5_m5" Position="216.202 439.944 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="363.5 178 0 1" PositionInProbeFrame="24.4158 19.5763 0.401236 1"/>
          <MiddleWire PositionInImageFrame="459.102 315.529 0 1" PositionInProbeFrame="34.6142 12.1849 -0.243366 1"/>
          <MiddleWire PositionInImageFrame="335.089 446.311 0 1" PositionInProbeFrame="44.3506 21.8271 -0.276619 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.480539"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.79711"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.381363"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="8.6994 -1.75443"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="2.65606 -1.68151"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="1.8668 2.02837"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="11.5734 -4.83699"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="5.73093 -2.2707"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="2.76402 2.9543"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="6.98074 -0.597628"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="4.94233 -1.09321"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="2.8812 -2.85003"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2584.78" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2584.780343"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="151" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="603.172 187.433 0"/>
          <Point WireName="8:L1_h1" Position="363.196 178.144 0"/>
          <Point WireName="9:M1_m1" Position="220.971 176.109 0"/>
          <Point WireName="4:G3_g3" Position="601.873 318.874 0"/>
          <Point WireName="5:H3_l3" Position="460.133 316.097 0"/>
          <Point WireName="6:M3_m3" Position="217.512 312.009 0"/>
          <Point WireName="1:H5_h5" Position="531.809 454.939 0"/>
          <Point WireName="2:L5_i5" Position="332.682 446.776 0"/>
          <Point WireName="3:M5_m5" Position="214.34 440.229 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="363.196 178.144 0 1" PositionInProbeFrame="24.3456 19.445 0.20393 1"/>
          <MiddleWire PositionInImageFrame="460.133 316.097 0 1" PositionInProbeFrame="34.5651 11.9585 -0.0375746 1"/>
          <MiddleWire PositionInImageFrame="332.682 446.776 0 1" PositionInProbeFrame="44.2966 21.8618 -0.117261 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.231756"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.562946"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.195797"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="8.07812 -0.545244"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="2.00114 -0.691296"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-0.812333 2.72341"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.5274 -3.437"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="5.15451 -0.883205"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-0.524174 4.29037"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="6.42879 0.727044"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="2.1938 0.18306"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="0.0516429 -1.82189"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2584.86" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2584.859686"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="152" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="601.251 188.25 0"/>
          <Point WireName="8:L1_h1" Position="363.088 178.158 0"/>
          <Point WireName="9:M1_m1" Position="219.863 176.942 0"/>
          <Point WireName="4:G3_g3" Position="599.797 319.745 0"/>
          <Point WireName="5:H3_l3" Position="457.198 316.396 0"/>
          <Point WireName="6:M3_m3" Position="215.844 312.732 0"/>
          <Point WireName="1:H5_h5" Position="530.107 455.209 0"/>
          <Point WireName="2:L5_i5" Position="330.892 447.415 0"/>
          <Point WireName="3:M5_m5" Position="211.687 441.135 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="363.088 178.158 0 1" PositionInProbeFrame="24.4135 19.3889 -0.107173 1"/>
          <MiddleWire PositionInImageFrame="457.198 316.396 0 1" PositionInProbeFrame="34.6381 12.0947 -0.340469 1"/>
          <MiddleWire PositionInImageFrame="330.892 447.415 0 1" PositionInProbeFrame="44.3641 21.8912 -0.39221 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.293279"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.671949"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.247352"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="6.77178 -1.14822"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="3.19006 -1.74959"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-1.32063 2.64639"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="9.22012 -3.99687"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.10558 -1.86403"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-1.4375 4.09289"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.64782 -0.359198"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="2.09841 -0.236772"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-1.69237 -1.84754"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2584.94" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2584.937486"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="153" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="598.889 190.311 0"/>
          <Point WireName="8:L1_h1" Position="361.07 180.554 0"/>
          <Point WireName="9:M1_m1" Position="215.622 178.719 0"/>
          <Point WireName="4:G3_g3" Position="597.539 321.879 0"/>
          <Point WireName="5:H3_l3" Position="453.189 319.159 0"/>
          <Point WireName="6:M3_m3" Position="213.543 314.238 0"/>
          <Point WireName="1:H5_h5" Position="526.9 457.953 0"/>
          <Point WireName="2:L5_i5" Position="328.23 449.435 0"/>
          <Point WireName="3:M5_m5" Position="208.702 442.585 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="361.07 180.554 0 1" PositionInProbeFrame="24.3774 19.228 -0.0249494 1"/>
          <MiddleWire PositionInImageFrame="453.189 319.159 0 1" PositionInProbeFrame="34.6034 12.2028 -0.282459 1"/>
          <MiddleWire PositionInImageFrame="328.23 449.435 0 1" PositionInProbeFrame="44.3297 21.8513 -0.189567 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.244236"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.512752"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.251386"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="3.90629 1.14215"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.32583 1.15585"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-6.08921 5.23078"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="6.65224 -1.63347"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.173988 1.42376"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-4.07208 6.40641"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="2.32161 2.71033"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-2.03675 2.3557"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-4.817 0.409967"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2585.02" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2585.016014"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="154" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="596.185 193.319 0"/>
          <Point WireName="8:L1_h1" Position="359.572 182.317 0"/>
          <Point WireName="9:M1_m1" Position="214.714 179.621 0"/>
          <Point WireName="4:G3_g3" Position="595.229 323.568 0"/>
          <Point WireName="5:H3_l3" Position="449.505 320.873 0"/>
          <Point WireName="6:M3_m3" Position="212.256 315.014 0"/>
          <Point WireName="1:H5_h5" Position="523.103 460.005 0"/>
          <Point WireName="2:L5_i5" Position="326.03 450.703 0"/>
          <Point WireName="3:M5_m5" Position="207.09 443.605 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="359.572 182.317 0 1" PositionInProbeFrame="24.7472 19.6714 -0.0312274 1"/>
          <MiddleWire PositionInImageFrame="449.505 320.873 0 1" PositionInProbeFrame="34.9787 12.8229 -0.561929 1"/>
          <MiddleWire PositionInImageFrame="326.03 450.703 0 1" PositionInProbeFrame="44.6872 22.3584 -0.27748 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.246841"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.89957"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.206756"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="6.83968 -1.71772"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="2.65588 -2.00494"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-1.41259 1.78956"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.4613 -5.80431"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.31859 -2.15648"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="0.706756 2.8473"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.11521 -0.835618"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="2.43944 -1.17531"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="0.118585 -2.89735"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2585.09" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2585.093643"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="155" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="596.812 193.318 0"/>
          <Point WireName="8:L1_h1" Position="363.071 182.588 0"/>
          <Point WireName="9:M1_m1" Position="216.715 179.98 0"/>
          <Point WireName="4:G3_g3" Position="595.824 323.758 0"/>
          <Point WireName="5:H3_l3" Position="450.499 321.324 0"/>
          <Point WireName="6:M3_m3" Position="213.727 315.607 0"/>
          <Point WireName="1:H5_h5" Position="524.541 460.07 0"/>
          <Point WireName="2:L5_i5" Position="329.359 450.916 0"/>
          <Point WireName="3:M5_m5" Position="208.026 445.309 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="363.071 182.588 0 1" PositionInProbeFrame="24.8848 19.5503 -0.3686 1"/>
          <MiddleWire PositionInImageFrame="450.499 321.324 0 1" PositionInProbeFrame="35.1422 12.8816 -0.595187 1"/>
          <MiddleWire PositionInImageFrame="329.359 450.916 0 1" PositionInProbeFrame="44.8114 22.2605 -0.786681 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.628242"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.03461"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.72905"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="8.04652 -4.23974"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="6.83919 -3.77213"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="1.14272 0.392551"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="11.8703 -8.13637"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="3.86214 -3.95853"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="2.96566 1.68305"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="7.59704 -3.1661"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="7.0583 -2.94803"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="2.07616 -2.95236"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2585.17" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2585.171729"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="156" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="596.986 194.083 0"/>
          <Point WireName="8:L1_h1" Position="364.329 183.805 0"/>
          <Point WireName="9:M1_m1" Position="216.82 181.354 0"/>
          <Point WireName="4:G3_g3" Position="596.279 325.158 0"/>
          <Point WireName="5:H3_l3" Position="448.605 322.08 0"/>
          <Point WireName="6:M3_m3" Position="213.492 315.866 0"/>
          <Point WireName="1:H5_h5" Position="524.771 461.467 0"/>
          <Point WireName="2:L5_i5" Position="331.987 450.733 0"/>
          <Point WireName="3:M5_m5" Position="209.459 444.889 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="364.329 183.805 0 1" PositionInProbeFrame="24.5788 19.1649 -0.195999 1"/>
          <MiddleWire PositionInImageFrame="448.605 322.08 0 1" PositionInProbeFrame="34.7972 12.7142 -0.587852 1"/>
          <MiddleWire PositionInImageFrame="331.987 450.733 0 1" PositionInProbeFrame="44.5054 21.7702 -0.760333 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.338428"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.837684"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.611504"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="4.44661 1.53444"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="2.24082 1.60029"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-2.4783 5.55869"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="8.15653 -1.74118"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.154468 1.43577"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-1.38963 5.71964"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="3.27275 3.00835"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="3.49382 0.937446"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-1.00542 0.391081"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2585.25" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2585.249629"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="157" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="597.608 196.879 0"/>
          <Point WireName="8:L1_h1" Position="366.227 186.952 0"/>
          <Point WireName="9:M1_m1" Position="214.636 186.327 0"/>
          <Point WireName="4:G3_g3" Position="593.576 327.009 0"/>
          <Point WireName="5:H3_l3" Position="442.17 325.012 0"/>
          <Point WireName="6:M3_m3" Position="212.061 322.378 0"/>
          <Point WireName="1:H5_h5" Position="522.434 463.406 0"/>
          <Point WireName="2:L5_i5" Position="333.002 454.555 0"/>
          <Point WireName="3:M5_m5" Position="208.111 448.008 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="366.227 186.952 0 1" PositionInProbeFrame="24.7145 18.9669 -0.184363 1"/>
          <MiddleWire PositionInImageFrame="442.17 325.012 0 1" PositionInProbeFrame="34.9055 13.0843 -0.776174 1"/>
          <MiddleWire PositionInImageFrame="333.002 454.555 0 1" PositionInProbeFrame="44.6308 21.5934 -0.885353 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.378892"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.980987"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.771204"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="5.50829 2.46823"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="1.62826 2.91372"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-4.23625 8.93227"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="5.98576 -1.7502"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-3.02968 2.74507"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-2.30163 10.6347"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="1.55891 3.13474"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="2.95193 2.98368"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-1.74068 1.9159"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2585.33" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2585.328071"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="158" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="597.447 202.235 0"/>
          <Point WireName="8:L1_h1" Position="366.984 190.78 0"/>
          <Point WireName="9:M1_m1" Position="212.595 186.491 0"/>
          <Point WireName="4:G3_g3" Position="592.494 330.479 0"/>
          <Point WireName="5:H3_l3" Position="439.364 328.9 0"/>
          <Point WireName="6:M3_m3" Position="209.131 324.457 0"/>
          <Point WireName="1:H5_h5" Position="520.975 468.232 0"/>
          <Point WireName="2:L5_i5" Position="333.191 458.54 0"/>
          <Point WireName="3:M5_m5" Position="203.271 450.976 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="366.984 190.78 0 1" PositionInProbeFrame="25.1466 19.184 0.0639594 1"/>
          <MiddleWire PositionInImageFrame="439.364 328.9 0 1" PositionInProbeFrame="35.3607 13.5794 -0.320992 1"/>
          <MiddleWire PositionInImageFrame="333.191 458.54 0 1" PositionInProbeFrame="45.0347 21.7429 -1.02182 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.269505"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.663982"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.879716"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="10.0484 1.53352"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="3.43016 1.0983"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-1.62573 4.16133"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.0343 -4.52955"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="3.17055 1.09264"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-0.152129 7.82045"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.65014 1.97869"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="5.65243 1.53109"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-1.07349 0.0326756"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2585.41" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2585.405743"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="159" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="594.697 203.944 0"/>
          <Point WireName="8:L1_h1" Position="366.663 189.212 0"/>
          <Point WireName="9:M1_m1" Position="211.265 183.371 0"/>
          <Point WireName="4:G3_g3" Position="590.076 332.678 0"/>
          <Point WireName="5:H3_l3" Position="435.608 328.11 0"/>
          <Point WireName="6:M3_m3" Position="207.292 321.388 0"/>
          <Point WireName="1:H5_h5" Position="518.952 468.26 0"/>
          <Point WireName="2:L5_i5" Position="332.53 456.824 0"/>
          <Point WireName="3:M5_m5" Position="200.768 448.953 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="366.663 189.212 0 1" PositionInProbeFrame="25.236 19.0004 0.12482 1"/>
          <MiddleWire PositionInImageFrame="435.608 328.11 0 1" PositionInProbeFrame="35.4482 13.652 -0.249868 1"/>
          <MiddleWire PositionInImageFrame="332.53 456.824 0 1" PositionInProbeFrame="45.1165 21.5754 -1.0416 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.131562"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.449191"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.887922"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="6.49206 1.84132"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="0.449543 -1.65911"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-3.78335 0.147398"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="6.98063 -3.7161"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.773572 -0.782778"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-2.64802 3.8737"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="3.15817 0.720999"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="3.04653 -1.28864"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-4.06216 -2.85254"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2585.48" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2585.484129"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="160" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="593.159 202.701 0"/>
          <Point WireName="8:L1_h1" Position="366.543 189.204 0"/>
          <Point WireName="9:M1_m1" Position="212.955 183.493 0"/>
          <Point WireName="4:G3_g3" Position="589.049 332.157 0"/>
          <Point WireName="5:H3_l3" Position="433.843 327.83 0"/>
          <Point WireName="6:M3_m3" Position="208.652 320.861 0"/>
          <Point WireName="1:H5_h5" Position="517.194 467.526 0"/>
          <Point WireName="2:L5_i5" Position="332.03 457.014 0"/>
          <Point WireName="3:M5_m5" Position="202.456 449.008 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="366.543 189.204 0 1" PositionInProbeFrame="25.2812 19.1772 0.179356 1"/>
          <MiddleWire PositionInImageFrame="433.843 327.83 0 1" PositionInProbeFrame="35.4848 13.9452 -0.532586 1"/>
          <MiddleWire PositionInImageFrame="332.03 457.014 0 1" PositionInProbeFrame="45.1582 21.8296 -0.906485 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.277344"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.770717"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.756276"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="6.70537 -0.62635"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="2.14748 -2.23379"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-0.385324 0.143261"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="8.04808 -5.44233"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.03159 -1.83538"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="0.764834 3.23861"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="3.83239 -1.01624"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="5.02155 -1.55033"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="0.0219711 -2.88701"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2585.56" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2585.562157"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="161" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="594.371 202.54 0"/>
          <Point WireName="8:L1_h1" Position="368.535 189.367 0"/>
          <Point WireName="9:M1_m1" Position="212.905 182.29 0"/>
          <Point WireName="4:G3_g3" Position="591.657 332.404 0"/>
          <Point WireName="5:H3_l3" Position="433.658 327.582 0"/>
          <Point WireName="6:M3_m3" Position="207.999 318.865 0"/>
          <Point WireName="1:H5_h5" Position="519.211 467.365 0"/>
          <Point WireName="2:L5_i5" Position="332.081 456.836 0"/>
          <Point WireName="3:M5_m5" Position="201.619 447.671 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="368.535 189.367 0 1" PositionInProbeFrame="25.1114 19.009 0.184671 1"/>
          <MiddleWire PositionInImageFrame="433.658 327.582 0 1" PositionInProbeFrame="35.3119 14.0246 -0.495342 1"/>
          <MiddleWire PositionInImageFrame="332.081 456.836 0 1" PositionInProbeFrame="44.9956 21.8333 -0.619452 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.212199"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.773276"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.47495"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="7.37191 1.31651"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="2.04133 0.194031"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-0.996441 1.45605"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.2585 -3.08593"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.08655 0.280399"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-0.301667 3.7645"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.59559 1.00647"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="3.72324 0.60178"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-1.08126 -1.69682"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2585.64" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2585.640614"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="162" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="594.669 200.77 0"/>
          <Point WireName="8:L1_h1" Position="368.837 186.99 0"/>
          <Point WireName="9:M1_m1" Position="212.925 181.458 0"/>
          <Point WireName="4:G3_g3" Position="591.967 330.72 0"/>
          <Point WireName="5:H3_l3" Position="431.382 324.493 0"/>
          <Point WireName="6:M3_m3" Position="208.114 316.742 0"/>
          <Point WireName="1:H5_h5" Position="519.316 464.667 0"/>
          <Point WireName="2:L5_i5" Position="333.157 453.92 0"/>
          <Point WireName="3:M5_m5" Position="201.431 446.208 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="368.837 186.99 0 1" PositionInProbeFrame="25.2334 18.9067 0.285556 1"/>
          <MiddleWire PositionInImageFrame="431.382 324.493 0 1" PositionInProbeFrame="35.4048 14.1211 -0.7756 1"/>
          <MiddleWire PositionInImageFrame="333.157 453.92 0 1" PositionInProbeFrame="45.1083 21.6539 -0.725458 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.354002"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="1.00496"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.627932"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="6.46498 -2.08609"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="0.412059 -3.78877"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-2.18537 -0.896933"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="9.40127 -6.39958"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.604583 -4.35197"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-1.35751 0.124177"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="4.57129 -3.29864"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="3.11701 -3.89649"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-2.40193 -4.67362"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2585.72" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2585.718257"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="163" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="594.502 200.629 0"/>
          <Point WireName="8:L1_h1" Position="372.826 186.254 0"/>
          <Point WireName="9:M1_m1" Position="213.775 181.169 0"/>
          <Point WireName="4:G3_g3" Position="591.451 330.309 0"/>
          <Point WireName="5:H3_l3" Position="430.323 324.368 0"/>
          <Point WireName="6:M3_m3" Position="209.763 316.931 0"/>
          <Point WireName="1:H5_h5" Position="518.809 464.801 0"/>
          <Point WireName="2:L5_i5" Position="336.201 454.077 0"/>
          <Point WireName="3:M5_m5" Position="202.48 446.255 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="372.826 186.254 0 1" PositionInProbeFrame="25.0825 18.7147 0.0452029 1"/>
          <MiddleWire PositionInImageFrame="430.323 324.368 0 1" PositionInProbeFrame="35.2675 14.354 -0.681824 1"/>
          <MiddleWire PositionInImageFrame="336.201 454.077 0 1" PositionInProbeFrame="44.9483 21.5814 -0.941602 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.328405"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.964108"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.818072"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="7.4564 -0.808189"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="3.6318 -2.61404"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-0.21932 1.25604"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.3643 -5.36438"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.81862 -2.50208"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="1.72717 2.7822"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.85605 -1.521"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="6.36852 -1.67902"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="0.403231 -2.13074"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2585.8" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2585.796443"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="164" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="595.614 200.774 0"/>
          <Point WireName="8:L1_h1" Position="375.531 186.199 0"/>
          <Point WireName="9:M1_m1" Position="214.245 180.198 0"/>
          <Point WireName="4:G3_g3" Position="592.292 330.444 0"/>
          <Point WireName="5:H3_l3" Position="429.612 324.639 0"/>
          <Point WireName="6:M3_m3" Position="210.625 315.942 0"/>
          <Point WireName="1:H5_h5" Position="518.82 465.372 0"/>
          <Point WireName="2:L5_i5" Position="338.695 454.102 0"/>
          <Point WireName="3:M5_m5" Position="203.172 445.707 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="375.531 186.199 0 1" PositionInProbeFrame="25.1995 18.5142 0.00393646 1"/>
          <MiddleWire PositionInImageFrame="429.612 324.639 0 1" PositionInProbeFrame="35.3828 14.4505 -0.661041 1"/>
          <MiddleWire PositionInImageFrame="338.695 454.102 0 1" PositionInProbeFrame="45.0526 21.4044 -1.12389 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.434643"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.984446"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="1.01961"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="8.0474 -2.60561"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="4.13669 -4.2731"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-0.303054 -0.909981"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="10.9217 -7.16055"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.46527 -3.75786"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="2.27378 0.609687"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.81566 -2.74544"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="7.60662 -3.15366"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="1.01741 -3.85096"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2585.89" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2585.889100"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="165" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="598.338 199.462 0"/>
          <Point WireName="8:L1_h1" Position="377.563 185.138 0"/>
          <Point WireName="9:M1_m1" Position="216.692 179.158 0"/>
          <Point WireName="4:G3_g3" Position="593.873 329.484 0"/>
          <Point WireName="5:H3_l3" Position="430.403 323.382 0"/>
          <Point WireName="6:M3_m3" Position="212.995 315.226 0"/>
          <Point WireName="1:H5_h5" Position="521.089 463.888 0"/>
          <Point WireName="2:L5_i5" Position="341.23 452.64 0"/>
          <Point WireName="3:M5_m5" Position="205.739 445.24 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="377.563 185.138 0 1" PositionInProbeFrame="24.8595 18.2899 0.692944 1"/>
          <MiddleWire PositionInImageFrame="430.403 323.382 0 1" PositionInProbeFrame="35.0253 14.2595 -0.20822 1"/>
          <MiddleWire PositionInImageFrame="341.23 452.64 0 1" PositionInProbeFrame="44.714 21.1175 -0.488564 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.594781"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.543801"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.37175"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="7.1917 1.25849"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.13675 -0.551"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-1.41913 2.92837"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="8.83423 -2.93743"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="3.47073 0.273975"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="0.991616 4.77862"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="4.33079 0.910817"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="3.41208 0.204315"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-0.155716 0.574724"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2586.04" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2586.044596"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="166" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="599.335 199.576 0"/>
          <Point WireName="8:L1_h1" Position="378.977 186 0"/>
          <Point WireName="9:M1_m1" Position="216.939 180.374 0"/>
          <Point WireName="4:G3_g3" Position="594.275 329.579 0"/>
          <Point WireName="5:H3_l3" Position="429.549 324.119 0"/>
          <Point WireName="6:M3_m3" Position="213.054 316.713 0"/>
          <Point WireName="1:H5_h5" Position="522.129 463.866 0"/>
          <Point WireName="2:L5_i5" Position="343.267 453.764 0"/>
          <Point WireName="3:M5_m5" Position="205.789 445.34 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="378.977 186 0 1" PositionInProbeFrame="24.8001 18.042 0.546679 1"/>
          <MiddleWire PositionInImageFrame="429.549 324.119 0 1" PositionInProbeFrame="34.9468 14.1389 -0.393497 1"/>
          <MiddleWire PositionInImageFrame="343.267 453.764 0 1" PositionInProbeFrame="44.6519 20.7534 -0.860678 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.418301"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.594666"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.743283"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="5.959 2.65624"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.81722 1.0455"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-3.35112 4.45328"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="6.72054 -1.58033"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.0383643 1.85496"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-1.41377 6.55262"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="2.57806 1.967"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="2.87452 1.94895"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-2.85601 0.940865"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2586.12" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2586.123751"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="167" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="598.536 200.844 0"/>
          <Point WireName="8:L1_h1" Position="383.46 188.361 0"/>
          <Point WireName="9:M1_m1" Position="216.861 182.659 0"/>
          <Point WireName="4:G3_g3" Position="593.5 330.144 0"/>
          <Point WireName="5:H3_l3" Position="426.806 325.073 0"/>
          <Point WireName="6:M3_m3" Position="212.42 317.966 0"/>
          <Point WireName="1:H5_h5" Position="522.069 465.341 0"/>
          <Point WireName="2:L5_i5" Position="344.231 455.115 0"/>
          <Point WireName="3:M5_m5" Position="206.038 446.491 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="383.46 188.361 0 1" PositionInProbeFrame="25.2731 17.7514 0.0257102 1"/>
          <MiddleWire PositionInImageFrame="426.806 325.073 0 1" PositionInProbeFrame="35.4271 14.4291 -0.469174 1"/>
          <MiddleWire PositionInImageFrame="344.231 455.115 0 1" PositionInProbeFrame="45.1352 20.8443 -0.800633 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.298687"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.700445"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.702122"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="6.56604 -3.06461"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="2.54392 -3.16169"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-2.05186 0.643507"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="7.64121 -7.98438"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.56859 -3.6874"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-0.38174 1.73094"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="4.49788 -3.358"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="4.65537 -3.13917"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-0.652034 -3.96458"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2586.22" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2586.215989"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="168" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="597.426 202.299 0"/>
          <Point WireName="8:L1_h1" Position="385.618 190.978 0"/>
          <Point WireName="9:M1_m1" Position="217.183 183.86 0"/>
          <Point WireName="4:G3_g3" Position="593.255 332.267 0"/>
          <Point WireName="5:H3_l3" Position="424.022 326.608 0"/>
          <Point WireName="6:M3_m3" Position="213.08 320.311 0"/>
          <Point WireName="1:H5_h5" Position="521.217 467.015 0"/>
          <Point WireName="2:L5_i5" Position="347.064 457.576 0"/>
          <Point WireName="3:M5_m5" Position="205.345 449.56 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="385.618 190.978 0 1" PositionInProbeFrame="25.3067 17.6614 -0.111825 1"/>
          <MiddleWire PositionInImageFrame="424.022 326.608 0 1" PositionInProbeFrame="35.4392 14.7789 -0.688423 1"/>
          <MiddleWire PositionInImageFrame="347.064 457.576 0 1" PositionInProbeFrame="45.1527 20.6782 -1.25641 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.351894"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.917654"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="1.13309"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="6.88175 -2.24496"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="4.49959 -1.0465"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-0.337432 1.61601"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="8.92532 -6.48288"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.882465 -2.50521"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="1.77476 3.86119"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.27263 -2.22377"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="7.71775 -1.10523"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="0.25478 -1.0959"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2586.31" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2586.306003"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="169" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="599.5 204.916 0"/>
          <Point WireName="8:L1_h1" Position="389.489 192.633 0"/>
          <Point WireName="9:M1_m1" Position="216.75 187.331 0"/>
          <Point WireName="4:G3_g3" Position="594.363 333.591 0"/>
          <Point WireName="5:H3_l3" Position="418.916 328.454 0"/>
          <Point WireName="6:M3_m3" Position="212.541 322.144 0"/>
          <Point WireName="1:H5_h5" Position="522.465 468.369 0"/>
          <Point WireName="2:L5_i5" Position="347.497 459.962 0"/>
          <Point WireName="3:M5_m5" Position="204.627 451.127 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="389.489 192.633 0 1" PositionInProbeFrame="25.2773 17.0792 0.271681 1"/>
          <MiddleWire PositionInImageFrame="418.916 328.454 0 1" PositionInProbeFrame="35.3606 14.8623 -0.673604 1"/>
          <MiddleWire PositionInImageFrame="347.497 459.962 0 1" PositionInProbeFrame="45.1348 20.3379 -0.407389 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.148134"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.784838"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.338112"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="4.59531 1.0552"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.33766 1.06812"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.14195 5.94512"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="5.72025 -4.45955"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-3.10508 0.442898"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-3.08945 6.5689"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="2.25203 -0.125469"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-0.366974 1.85268"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-4.74127 1.36252"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2586.39" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2586.394825"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="170" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="598.709 207.54 0"/>
          <Point WireName="8:L1_h1" Position="390.734 193.277 0"/>
          <Point WireName="9:M1_m1" Position="219.056 186.267 0"/>
          <Point WireName="4:G3_g3" Position="594.168 335.967 0"/>
          <Point WireName="5:H3_l3" Position="418.232 329.724 0"/>
          <Point WireName="6:M3_m3" Position="215.406 322.193 0"/>
          <Point WireName="1:H5_h5" Position="522.693 469.901 0"/>
          <Point WireName="2:L5_i5" Position="350.888 460.245 0"/>
          <Point WireName="3:M5_m5" Position="206.995 450.102 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="390.734 193.277 0 1" PositionInProbeFrame="25.2646 17.3002 0.698392 1"/>
          <MiddleWire PositionInImageFrame="418.232 329.724 0 1" PositionInProbeFrame="35.3269 15.2433 -0.490478 1"/>
          <MiddleWire PositionInImageFrame="350.888 460.245 0 1" PositionInProbeFrame="45.1117 20.4051 -0.34469 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.623997"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.763151"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.347138"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="6.66332 4.26812"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-0.228157 2.02386"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="0.0403558 5.29051"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="8.34093 -1.49436"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.08974 2.40512"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="2.60856 7.02723"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="5.25603 1.96603"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="3.54376 2.47687"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="0.416424 0.747073"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2586.55" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2586.547145"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="171" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="599.163 206.977 0"/>
          <Point WireName="8:L1_h1" Position="390.734 193.543 0"/>
          <Point WireName="9:M1_m1" Position="217.381 185.733 0"/>
          <Point WireName="4:G3_g3" Position="594.76 336.157 0"/>
          <Point WireName="5:H3_l3" Position="416.15 330.121 0"/>
          <Point WireName="6:M3_m3" Position="213.953 322.28 0"/>
          <Point WireName="1:H5_h5" Position="522.545 470.059 0"/>
          <Point WireName="2:L5_i5" Position="351.207 460.024 0"/>
          <Point WireName="3:M5_m5" Position="206.551 450.13 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="390.734 193.543 0 1" PositionInProbeFrame="25.3265 17.0073 0.926215 1"/>
          <MiddleWire PositionInImageFrame="416.15 330.121 0 1" PositionInProbeFrame="35.3725 15.141 -0.41411 1"/>
          <MiddleWire PositionInImageFrame="351.207 460.024 0 1" PositionInProbeFrame="45.1728 20.1257 -0.116283 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.77692"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.570783"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.125245"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="4.12511 3.01729"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-5.35534 1.49119"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-4.6279 4.10091"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="5.94894 -1.98955"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.836818 2.25961"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-1.82866 6.46079"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="2.13324 1.44686"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-0.754576 1.49449"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-3.0041 0.124375"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2586.64" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2586.635352"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="172" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="598.223 207.35 0"/>
          <Point WireName="8:L1_h1" Position="392.139 193.361 0"/>
          <Point WireName="9:M1_m1" Position="217.242 185.658 0"/>
          <Point WireName="4:G3_g3" Position="593.622 336.979 0"/>
          <Point WireName="5:H3_l3" Position="413.988 329.968 0"/>
          <Point WireName="6:M3_m3" Position="213.631 323.102 0"/>
          <Point WireName="1:H5_h5" Position="521.355 470.487 0"/>
          <Point WireName="2:L5_i5" Position="351.397 459.968 0"/>
          <Point WireName="3:M5_m5" Position="205.407 450.927 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="392.139 193.361 0 1" PositionInProbeFrame="25.3334 16.7172 0.763772 1"/>
          <MiddleWire PositionInImageFrame="413.988 329.968 0 1" PositionInProbeFrame="35.3684 15.1019 -0.512989 1"/>
          <MiddleWire PositionInImageFrame="351.397 459.968 0 1" PositionInProbeFrame="45.1834 19.8544 -0.247502 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.64056"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.634797"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.34655"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="1.47856 3.5567"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-6.42604 1.14589"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-6.45229 3.65815"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="2.93522 -1.00848"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-4.07041 2.06583"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-4.00556 6.90806"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-1.09957 1.93823"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-3.2429 1.22259"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-6.173 0.538637"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2586.72" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2586.721300"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="173" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="599.321 206.977 0"/>
          <Point WireName="8:L1_h1" Position="396.139 192.124 0"/>
          <Point WireName="9:M1_m1" Position="218.03 185.042 0"/>
          <Point WireName="4:G3_g3" Position="594.744 336.73 0"/>
          <Point WireName="5:H3_l3" Position="414.222 328.18 0"/>
          <Point WireName="6:M3_m3" Position="213.856 321.446 0"/>
          <Point WireName="1:H5_h5" Position="522.83 469.424 0"/>
          <Point WireName="2:L5_i5" Position="354.145 458.838 0"/>
          <Point WireName="3:M5_m5" Position="206.394 449.933 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="396.139 192.124 0 1" PositionInProbeFrame="25.2676 16.6577 0.574123 1"/>
          <MiddleWire PositionInImageFrame="414.222 328.18 0 1" PositionInProbeFrame="35.3114 15.346 -0.303869 1"/>
          <MiddleWire PositionInImageFrame="354.145 458.838 0 1" PositionInProbeFrame="45.117 19.9419 -0.237959 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.415777"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.465804"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.137321"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="4.89071 3.82414"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.86603 0.720813"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-3.38371 4.20173"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="6.51206 -0.598215"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.417372 1.28616"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-1.35942 6.43025"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="2.96609 1.63991"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="0.53297 0.998351"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-2.62341 0.742442"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2586.81" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2586.806223"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="174" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="599.56 205.566 0"/>
          <Point WireName="8:L1_h1" Position="398.514 191.668 0"/>
          <Point WireName="9:M1_m1" Position="217.766 184.362 0"/>
          <Point WireName="4:G3_g3" Position="594.893 334.823 0"/>
          <Point WireName="5:H3_l3" Position="412.408 326.216 0"/>
          <Point WireName="6:M3_m3" Position="213.253 319.852 0"/>
          <Point WireName="1:H5_h5" Position="523.292 468.509 0"/>
          <Point WireName="2:L5_i5" Position="355.848 457.673 0"/>
          <Point WireName="3:M5_m5" Position="206.202 448.711 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="398.514 191.668 0 1" PositionInProbeFrame="25.51 16.416 0.536754 1"/>
          <MiddleWire PositionInImageFrame="412.408 326.216 0 1" PositionInProbeFrame="35.5449 15.4304 -0.21673 1"/>
          <MiddleWire PositionInImageFrame="355.848 457.673 0 1" PositionInProbeFrame="45.3565 19.7796 -0.234608 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.433357"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.427016"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.276148"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="4.51055 -0.854472"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-2.24869 -3.0243"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-4.26928 0.458163"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="6.11756 -5.76763"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.20507 -3.71707"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-2.5082 1.77742"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="2.9604 -2.50034"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="0.211036 -3.39441"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-3.28421 -3.53451"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2586.89" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2586.890298"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="175" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="599.003 204.534 0"/>
          <Point WireName="8:L1_h1" Position="398.902 191.47 0"/>
          <Point WireName="9:M1_m1" Position="220.052 182.732 0"/>
          <Point WireName="4:G3_g3" Position="594.379 333.944 0"/>
          <Point WireName="5:H3_l3" Position="411.918 325.65 0"/>
          <Point WireName="6:M3_m3" Position="216.784 318.386 0"/>
          <Point WireName="1:H5_h5" Position="522.975 467.935 0"/>
          <Point WireName="2:L5_i5" Position="357.456 457.133 0"/>
          <Point WireName="3:M5_m5" Position="210.13 448.38 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="398.902 191.47 0 1" PositionInProbeFrame="25.2913 16.5194 0.993278 1"/>
          <MiddleWire PositionInImageFrame="411.918 325.65 0 1" PositionInProbeFrame="35.3026 15.6028 -0.119555 1"/>
          <MiddleWire PositionInImageFrame="357.456 457.133 0 1" PositionInProbeFrame="45.149 19.8121 0.246613 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.835541"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.359195"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.395982"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="4.54341 1.93195"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.62249 -0.167465"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-1.33525 1.44255"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="5.82417 -2.84271"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.43271 -0.908044"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="1.30066 2.91125"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="2.50355 0.515025"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-0.2208 -0.987904"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="0.551834 -1.28092"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2586.97" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2586.972725"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="176" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="601.374 201.687 0"/>
          <Point WireName="8:L1_h1" Position="402.79 188.898 0"/>
          <Point WireName="9:M1_m1" Position="220.552 178.587 0"/>
          <Point WireName="4:G3_g3" Position="596.752 331.852 0"/>
          <Point WireName="5:H3_l3" Position="409.93 323.298 0"/>
          <Point WireName="6:M3_m3" Position="217.45 314.793 0"/>
          <Point WireName="1:H5_h5" Position="525.456 466.11 0"/>
          <Point WireName="2:L5_i5" Position="360.128 455.185 0"/>
          <Point WireName="3:M5_m5" Position="210.365 444.846 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="402.79 188.898 0 1" PositionInProbeFrame="24.9054 16.0404 0.78789 1"/>
          <MiddleWire PositionInImageFrame="409.93 323.298 0 1" PositionInProbeFrame="34.889 15.5967 -0.480585 1"/>
          <MiddleWire PositionInImageFrame="360.128 455.185 0 1" PositionInProbeFrame="44.7661 19.4166 0.179905 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.62894"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.608085"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.331975"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="3.57115 4.30571"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-4.19727 2.33983"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-4.18256 2.3655"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="4.7883 0.289267"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.7847 1.95888"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-1.44519 4.39012"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="1.50986 3.8918"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-2.05458 2.14133"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-2.69101 0.261117"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2587.05" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2587.054274"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="177" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="601.88 198.413 0"/>
          <Point WireName="8:L1_h1" Position="407.988 184.735 0"/>
          <Point WireName="9:M1_m1" Position="218.127 176.054 0"/>
          <Point WireName="4:G3_g3" Position="597.546 327.345 0"/>
          <Point WireName="5:H3_l3" Position="406.544 319.021 0"/>
          <Point WireName="6:M3_m3" Position="214.515 312.209 0"/>
          <Point WireName="1:H5_h5" Position="525.553 461.431 0"/>
          <Point WireName="2:L5_i5" Position="361.431 451.335 0"/>
          <Point WireName="3:M5_m5" Position="207.411 441.974 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="407.988 184.735 0 1" PositionInProbeFrame="25.0565 15.731 0.718294 1"/>
          <MiddleWire PositionInImageFrame="406.544 319.021 0 1" PositionInProbeFrame="35.0341 16.0005 0.0200593 1"/>
          <MiddleWire PositionInImageFrame="361.431 451.335 0 1" PositionInProbeFrame="44.909 19.4434 0.482858 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.610866"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.381393"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.655344"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="6.22884 -1.41551"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-2.35459 -3.91175"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-4.51694 -1.26701"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="8.14978 -6.63861"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.84559 -3.75784"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-1.87347 0.732483"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="4.58024 -2.95695"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-1.9534 -3.54424"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-2.72154 -3.65779"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2587.13" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2587.134995"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="178" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="600.541 197.314 0"/>
          <Point WireName="8:L1_h1" Position="410.049 181.843 0"/>
          <Point WireName="9:M1_m1" Position="220.123 172.393 0"/>
          <Point WireName="4:G3_g3" Position="595.097 325.026 0"/>
          <Point WireName="5:H3_l3" Position="405.626 315.222 0"/>
          <Point WireName="6:M3_m3" Position="216.398 309.473 0"/>
          <Point WireName="1:H5_h5" Position="524.308 459.184 0"/>
          <Point WireName="2:L5_i5" Position="365.301 447.635 0"/>
          <Point WireName="3:M5_m5" Position="208.845 438.788 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="410.049 181.843 0 1" PositionInProbeFrame="24.4085 15.2954 0.855414 1"/>
          <MiddleWire PositionInImageFrame="405.626 315.222 0 1" PositionInProbeFrame="34.3879 15.7057 0.348021 1"/>
          <MiddleWire PositionInImageFrame="365.301 447.635 0 1" PositionInProbeFrame="44.2674 18.7375 0.211369 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.692265"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.3001"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.446435"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="1.01216 7.27589"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-6.48972 1.8694"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-6.31432 2.87513"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="1.19643 0.813495"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.0975512 1.37072"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-4.41124 5.78084"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-1.78222 4.21758"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-5.38568 1.21643"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-6.33559 0.92218"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2587.21" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2587.214994"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="179" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="600.844 193.976 0"/>
          <Point WireName="8:L1_h1" Position="411.928 180.735 0"/>
          <Point WireName="9:M1_m1" Position="221.752 169.785 0"/>
          <Point WireName="4:G3_g3" Position="596.243 323.25 0"/>
          <Point WireName="5:H3_l3" Position="404.537 314.054 0"/>
          <Point WireName="6:M3_m3" Position="218.516 306.696 0"/>
          <Point WireName="1:H5_h5" Position="524.688 457.257 0"/>
          <Point WireName="2:L5_i5" Position="367.739 446.078 0"/>
          <Point WireName="3:M5_m5" Position="211.299 436.281 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="411.928 180.735 0 1" PositionInProbeFrame="24.3605 15.1987 0.806569 1"/>
          <MiddleWire PositionInImageFrame="404.537 314.054 0 1" PositionInProbeFrame="34.3141 15.9366 0.0370571 1"/>
          <MiddleWire PositionInImageFrame="367.739 446.078 0 1" PositionInProbeFrame="44.2041 18.7155 0.11455 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.622753"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.091545"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.249134"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="1.21673 3.82603"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-5.45087 1.3741"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-4.85332 1.71749"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="2.71727 -1.04665"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.0756731 0.949942"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-1.98706 4.48269"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-0.565638 2.49502"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-2.72524 0.479861"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-3.10241 -0.0790583"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2587.29" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2587.294048"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="180" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="603.159 189.988 0"/>
          <Point WireName="8:L1_h1" Position="417.444 177.136 0"/>
          <Point WireName="9:M1_m1" Position="221.781 169.523 0"/>
          <Point WireName="4:G3_g3" Position="598.97 319.855 0"/>
          <Point WireName="5:H3_l3" Position="401.823 310.758 0"/>
          <Point WireName="6:M3_m3" Position="217.597 304.522 0"/>
          <Point WireName="1:H5_h5" Position="526.468 452.948 0"/>
          <Point WireName="2:L5_i5" Position="372.725 443.257 0"/>
          <Point WireName="3:M5_m5" Position="210.34 434.674 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="417.444 177.136 0 1" PositionInProbeFrame="24.3508 14.8558 0.749362 1"/>
          <MiddleWire PositionInImageFrame="401.823 310.758 0 1" PositionInProbeFrame="34.2821 16.1989 0.0942822 1"/>
          <MiddleWire PositionInImageFrame="372.725 443.257 0 1" PositionInProbeFrame="44.1918 18.3103 -0.184738 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.557675"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.15676"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.24506"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="3.4181 0.412464"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.78162 -2.14882"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-4.91136 1.45219"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="5.1526 -3.86719"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="0.999423 -1.83903"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-3.17149 2.304"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.748795 -1.338"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-1.25561 -2.28123"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-4.50584 -1.69127"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2587.37" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2587.372692"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="181" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="603.044 189.01 0"/>
          <Point WireName="8:L1_h1" Position="421.423 175.252 0"/>
          <Point WireName="9:M1_m1" Position="224.347 166.628 0"/>
          <Point WireName="4:G3_g3" Position="599.011 317.86 0"/>
          <Point WireName="5:H3_l3" Position="401.237 308.071 0"/>
          <Point WireName="6:M3_m3" Position="221.198 302.488 0"/>
          <Point WireName="1:H5_h5" Position="526.584 449.933 0"/>
          <Point WireName="2:L5_i5" Position="376.63 440.958 0"/>
          <Point WireName="3:M5_m5" Position="214.097 432.184 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="421.423 175.252 0 1" PositionInProbeFrame="24.2113 14.6748 0.324051 1"/>
          <MiddleWire PositionInImageFrame="401.237 308.071 0 1" PositionInProbeFrame="34.1183 16.4721 -0.292148 1"/>
          <MiddleWire PositionInImageFrame="376.63 440.958 0 1" PositionInProbeFrame="44.0371 18.2588 -0.595155 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.224746"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.509662"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.570131"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="3.92647 0.526667"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="0.747066 -2.22906"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-1.79067 1.14098"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="6.27689 -4.74033"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="1.54881 -2.62703"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="1.44313 2.88402"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="2.39604 -2.95128"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="4.05045 -2.57912"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="0.725803 -1.53738"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2587.45" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2587.449941"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="182" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="603.841 188.807 0"/>
          <Point WireName="8:L1_h1" Position="423.289 176.048 0"/>
          <Point WireName="9:M1_m1" Position="226.493 164.388 0"/>
          <Point WireName="4:G3_g3" Position="600.059 317.661 0"/>
          <Point WireName="5:H3_l3" Position="400.216 308.021 0"/>
          <Point WireName="6:M3_m3" Position="223.707 300.367 0"/>
          <Point WireName="1:H5_h5" Position="527.886 450.316 0"/>
          <Point WireName="2:L5_i5" Position="378.729 441.142 0"/>
          <Point WireName="3:M5_m5" Position="216.985 429.809 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="423.289 176.048 0 1" PositionInProbeFrame="23.8796 14.0983 0.683632 1"/>
          <MiddleWire PositionInImageFrame="400.216 308.021 0 1" PositionInProbeFrame="33.7762 16.0939 -0.257732 1"/>
          <MiddleWire PositionInImageFrame="378.729 441.142 0 1" PositionInProbeFrame="43.73 17.6013 -0.100868 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.595616"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.409454"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.395969"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="-2.05947 6.06311"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-6.79376 2.99843"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-6.31803 2.21665"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="-0.209406 0.766062"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-4.05923 1.93337"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-3.47236 4.04415"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-4.56964 2.69849"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-4.3982 1.75868"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-4.56267 -0.664384"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2587.53" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2587.526655"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="183" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="606.694 185.435 0"/>
          <Point WireName="8:L1_h1" Position="423.918 174.674 0"/>
          <Point WireName="9:M1_m1" Position="225.768 164.242 0"/>
          <Point WireName="4:G3_g3" Position="602.352 314.278 0"/>
          <Point WireName="5:H3_l3" Position="399.22 307.075 0"/>
          <Point WireName="6:M3_m3" Position="223.541 300.006 0"/>
          <Point WireName="1:H5_h5" Position="529.893 447.609 0"/>
          <Point WireName="2:L5_i5" Position="378.242 440.628 0"/>
          <Point WireName="3:M5_m5" Position="216.977 429.985 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="423.918 174.674 0 1" PositionInProbeFrame="24.0587 14.5918 0.880734 1"/>
          <MiddleWire PositionInImageFrame="399.22 307.075 0 1" PositionInProbeFrame="33.9248 16.7486 -0.458181 1"/>
          <MiddleWire PositionInImageFrame="378.242 440.628 0 1" PositionInProbeFrame="43.8922 18.2927 0.312964 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.692157"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.680072"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.47662"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="6.44971 -0.681853"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.40334 -0.740259"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-1.4879 0.946674"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="8.44104 -5.95165"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="2.02298 -1.11882"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="2.61805 2.59817"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="4.47977 -2.92946"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="1.58599 -0.809327"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="2.38672 -1.53636"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2587.6" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2587.601397"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="184" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="608.081 183.919 0"/>
          <Point WireName="8:L1_h1" Position="428.358 172.86 0"/>
          <Point WireName="9:M1_m1" Position="226.642 164.763 0"/>
          <Point WireName="4:G3_g3" Position="603.993 313.321 0"/>
          <Point WireName="5:H3_l3" Position="399.653 305.522 0"/>
          <Point WireName="6:M3_m3" Position="223.669 300.054 0"/>
          <Point WireName="1:H5_h5" Position="531.606 446.098 0"/>
          <Point WireName="2:L5_i5" Position="381.249 439.483 0"/>
          <Point WireName="3:M5_m5" Position="216.923 430.05 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="428.358 172.86 0 1" PositionInProbeFrame="23.902 13.8234 0.500301 1"/>
          <MiddleWire PositionInImageFrame="399.653 305.522 0 1" PositionInProbeFrame="33.7762 16.243 -0.411578 1"/>
          <MiddleWire PositionInImageFrame="381.249 439.483 0 1" PositionInProbeFrame="43.7469 17.5354 -0.0231314 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.319396"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.496942"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.237569"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="1.5152 0.57112"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.91476 -0.526307"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-6.86716 2.73715"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="3.2866 -4.17092"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-3.66971 -0.687736"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-3.97915 3.8849"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-1.06365 -1.98413"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-3.07539 -0.120611"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-4.8656 -0.263371"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2587.68" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2587.683151"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="185" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="608.695 183.835 0"/>
          <Point WireName="8:L1_h1" Position="434.423 173.369 0"/>
          <Point WireName="9:M1_m1" Position="228.779 163.7 0"/>
          <Point WireName="4:G3_g3" Position="605.012 313.619 0"/>
          <Point WireName="5:H3_l3" Position="399.049 305.03 0"/>
          <Point WireName="6:M3_m3" Position="225.548 298.943 0"/>
          <Point WireName="1:H5_h5" Position="534.061 447.44 0"/>
          <Point WireName="2:L5_i5" Position="386.191 438.776 0"/>
          <Point WireName="3:M5_m5" Position="219.954 428.556 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="434.423 173.369 0 1" PositionInProbeFrame="23.6676 13.4189 0.331844 1"/>
          <MiddleWire PositionInImageFrame="399.049 305.03 0 1" PositionInProbeFrame="33.5384 16.3724 -0.113541 1"/>
          <MiddleWire PositionInImageFrame="386.191 438.776 0 1" PositionInProbeFrame="43.5208 17.3057 0.197675 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.262426"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.266075"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.304221"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="1.8144 4.1188"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-1.72028 3.0752"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.00998 4.57381"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="3.7603 -0.241307"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.893687 2.27963"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-2.61092 5.67276"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.620452 2.86719"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-2.03529 2.21697"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-2.57568 1.14136"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2587.76" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2587.756791"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="186" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="609.235 183.395 0"/>
          <Point WireName="8:L1_h1" Position="434.02 173.697 0"/>
          <Point WireName="9:M1_m1" Position="228.232 164.263 0"/>
          <Point WireName="4:G3_g3" Position="605.341 312.352 0"/>
          <Point WireName="5:H3_l3" Position="396.559 305.212 0"/>
          <Point WireName="6:M3_m3" Position="225.118 299.572 0"/>
          <Point WireName="1:H5_h5" Position="532.911 447.301 0"/>
          <Point WireName="2:L5_i5" Position="386.696 439.008 0"/>
          <Point WireName="3:M5_m5" Position="219.502 429.475 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="434.02 173.697 0 1" PositionInProbeFrame="23.9298 13.4174 0.593137 1"/>
          <MiddleWire PositionInImageFrame="396.559 305.212 0 1" PositionInProbeFrame="33.7754 16.5311 -0.309249 1"/>
          <MiddleWire PositionInImageFrame="386.696 439.008 0 1" PositionInProbeFrame="43.7729 17.1894 0.0959053 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.367946"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.388099"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.216351"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="1.8699 -0.0352315"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.84628 -0.10615"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-6.06881 2.02298"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="3.79481 -5.21381"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-2.53242 -0.853905"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-3.36494 3.19635"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-0.640089 -0.868186"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-2.48318 -0.961003"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-3.16223 -1.03593"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2587.83" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2587.830581"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="187" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="609.488 184.877 0"/>
          <Point WireName="8:L1_h1" Position="434.788 174.13 0"/>
          <Point WireName="9:M1_m1" Position="227.925 165.787 0"/>
          <Point WireName="4:G3_g3" Position="605.044 313.272 0"/>
          <Point WireName="5:H3_l3" Position="394.913 306.531 0"/>
          <Point WireName="6:M3_m3" Position="224.578 301.408 0"/>
          <Point WireName="1:H5_h5" Position="533.352 448.24 0"/>
          <Point WireName="2:L5_i5" Position="387.483 440.499 0"/>
          <Point WireName="3:M5_m5" Position="218.153 431.557 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="434.788 174.13 0 1" PositionInProbeFrame="23.8501 13.4504 0.912899 1"/>
          <MiddleWire PositionInImageFrame="394.913 306.531 0 1" PositionInProbeFrame="33.6889 16.7152 -0.0439538 1"/>
          <MiddleWire PositionInImageFrame="387.483 440.499 0 1" PositionInProbeFrame="43.6921 17.1853 0.339117 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.67096"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.187737"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.414798"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="3.14112 2.63895"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-4.73939 1.38519"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-5.36069 4.77835"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="4.53023 -3.0929"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-0.280462 1.85007"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-2.87382 6.27249"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.848999 1.28562"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-2.94023 1.63054"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-3.46535 2.29443"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2587.91" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2587.909860"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="188" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="609.175 186.394 0"/>
          <Point WireName="8:L1_h1" Position="436.918 174.474 0"/>
          <Point WireName="9:M1_m1" Position="227.681 166.513 0"/>
          <Point WireName="4:G3_g3" Position="605.306 314.705 0"/>
          <Point WireName="5:H3_l3" Position="393.137 307.309 0"/>
          <Point WireName="6:M3_m3" Position="224.168 301.692 0"/>
          <Point WireName="1:H5_h5" Position="533.842 449.309 0"/>
          <Point WireName="2:L5_i5" Position="389.334 441.466 0"/>
          <Point WireName="3:M5_m5" Position="216.087 432.183 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="436.918 174.474 0 1" PositionInProbeFrame="24.1806 13.1658 0.712444 1"/>
          <MiddleWire PositionInImageFrame="393.137 307.309 0 1" PositionInProbeFrame="33.9994 16.7703 -0.143927 1"/>
          <MiddleWire PositionInImageFrame="389.334 441.466 0 1" PositionInProbeFrame="44.0105 16.9267 -0.0257504 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.523054"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.244117"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.233195"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="1.65177 -0.661072"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-4.8345 -2.74104"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-6.82126 1.59968"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="3.8984 -6.46095"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-1.93602 -1.60953"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-4.21902 2.66867"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="0.719679 -2.27762"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-2.50028 -1.73329"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-6.18438 -0.950944"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2587.99" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2587.990555"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="189" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="7:G1_g1" Position="607.278 188.094 0"/>
          <Point WireName="8:L1_h1" Position="437.615 176.394 0"/>
          <Point WireName="9:M1_m1" Position="226.223 168.602 0"/>
          <Point WireName="4:G3_g3" Position="603.391 316.19 0"/>
          <Point WireName="5:H3_l3" Position="389.463 309.454 0"/>
          <Point WireName="6:M3_m3" Position="221.759 304.166 0"/>
          <Point WireName="1:H5_h5" Position="530.755 451.607 0"/>
          <Point WireName="2:L5_i5" Position="388.175 443.778 0"/>
          <Point WireName="3:M5_m5" Position="213.379 434.37 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="437.615 176.394 0 1" PositionInProbeFrame="24.1532 13.0784 0.460071 1"/>
          <MiddleWire PositionInImageFrame="389.463 309.454 0 1" PositionInProbeFrame="33.9651 16.9818 -0.249516 1"/>
          <MiddleWire PositionInImageFrame="388.175 443.778 0 1" PositionInProbeFrame="43.9847 16.8739 -0.246842 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="8:L1_h1" ErrorMm="0.277014"/>
          <ReprojectionError3D WireName="5:H3_l3" ErrorMm="0.349693"/>
          <ReprojectionError3D WireName="2:L5_i5" ErrorMm="0.39852"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="7:G1_g1" ErrorPx="1.06473 1.58911"/>
          <ReprojectionError2D WireName="8:L1_h1" ErrorPx="-3.58417 -0.461028"/>
          <ReprojectionError2D WireName="9:M1_m1" ErrorPx="-6.95607 3.9135"/>
          <ReprojectionError2D WireName="4:G3_g3" ErrorPx="3.19605 -4.42897"/>
          <ReprojectionError2D WireName="5:H3_l3" ErrorPx="-3.57289 0.950445"/>
          <ReprojectionError2D WireName="6:M3_m3" ErrorPx="-5.40211 5.36324"/>
          <ReprojectionError2D WireName="1:H5_h5" ErrorPx="-1.25044 0.510756"/>
          <ReprojectionError2D WireName="2:L5_i5" ErrorPx="-3.21816 0.905413"/>
          <ReprojectionError2D WireName="3:M5_m5" ErrorPx="-7.76447 1.45368"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="2588.07" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="2588.069843"/>
        </TrackedFrame>
      </Frame>
    </CalibrationData>
  </ErrorReport>
  <CalibrationFile Timestamp="110713_204145" FileName="110713_204145.Calibration.results.xml"/>
</ProbeCalibrationResult>
