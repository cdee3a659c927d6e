<ProbeCalibrationResult version="2.0">
  <CalibrationResults>
    <Transform From="Image" To="Probe"
      Matrix="
        0.00183186	0.0729281	-0.0100928	11.1551
        -0.0777188	0.00280788	0.00822424	45.9713
        0.008793	0.00953226	0.0747944	-7.35909
        0	0	0	1"
      />
  </CalibrationResults>
  <ErrorReport>
    <ReprojectionError3DStatistics ValidationMeanMm="1.24684" ValidationStdDevMm="0.493905" CalibrationMeanMm="1.15532" CalibrationStdDevMm="0.519517"/>
    <ReprojectionError2DStatistics>
      <Wire Name="1:E2_e2" ValidationMeanPx="-6.4795 1.18725" ValidationStdDevPx="4.11198 5.13196" CalibrationMeanPx="-1.63602 1.31934" CalibrationStdDevPx="4.51839 3.16271"/>
      <Wire Name="2:I2_f2" ValidationMeanPx="-13.0543 -0.41946" ValidationStdDevPx="6.81749 5.48478" CalibrationMeanPx="-1.99287 -0.433235" CalibrationStdDevPx="6.03751 3.12497"/>
      <Wire Name="3:J2_j2" ValidationMeanPx="-5.42349 1.28502" ValidationStdDevPx="4.7094 5.24278" CalibrationMeanPx="0.455207 -1.21288" CalibrationStdDevPx="3.52169 3.76533"/>
      <Wire Name="4:E3_e3" ValidationMeanPx="-2.74697 -1.70896" ValidationStdDevPx="4.03831 5.47028" CalibrationMeanPx="0.341584 -0.334342" CalibrationStdDevPx="3.91362 3.262"/>
      <Wire Name="5:F3_j3" ValidationMeanPx="-2.74472 1.61183" ValidationStdDevPx="4.58216 5.39156" CalibrationMeanPx="-0.16129 0.968485" CalibrationStdDevPx="11.9869 3.91676"/>
      <Wire Name="6:K3_k3" ValidationMeanPx="-5.73567 0.91342" ValidationStdDevPx="5.21453 5.16881" CalibrationMeanPx="2.45703 -1.74053" CalibrationStdDevPx="4.01547 3.7674"/>
      <Wire Name="7:E4_e4" ValidationMeanPx="-4.32818 -6.31271" ValidationStdDevPx="4.4157 5.63473" CalibrationMeanPx="-1.09014 -4.19274" CalibrationStdDevPx="4.37489 3.48438"/>
      <Wire Name="8:J4_f4" ValidationMeanPx="-12.6394 -3.17008" ValidationStdDevPx="9.20519 4.87443" CalibrationMeanPx="0.192763 -1.23008" CalibrationStdDevPx="7.99791 3.71498"/>
      <Wire Name="9:K4_k4" ValidationMeanPx="-6.82891 -1.61709" ValidationStdDevPx="5.25761 5.29357" CalibrationMeanPx="0.658937 -3.0034" CalibrationStdDevPx="4.32476 3.62594"/>
    </ReprojectionError2DStatistics>
    <ValidationData>
      <Frame Index="0" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="584.51 286.834 0"/>
          <Point WireName="2:I2_f2" Position="446.906 276.884 0"/>
          <Point WireName="3:J2_j2" Position="267.286 264.385 0"/>
          <Point WireName="4:E3_e3" Position="583.875 353.563 0"/>
          <Point WireName="5:F3_j3" Position="369.026 342.346 0"/>
          <Point WireName="6:K3_k3" Position="200.593 329.574 0"/>
          <Point WireName="7:E4_e4" Position="580.582 418.977 0"/>
          <Point WireName="8:J4_f4" Position="401.813 410.33 0"/>
          <Point WireName="9:K4_k4" Position="194.531 396.324 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.49876"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.14178"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.4437"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.55211 2.94716"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-12.7558 1.42277"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-4.80702 0.951107"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-3.26533 0.161547"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="3.56004 3.15879"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-3.78495 0.716131"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-2.6359 -3.93928"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-13.0951 -1.79341"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-5.92423 -2.04842"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="440.323" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="440.323414"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="1" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="584.663 286.906 0"/>
          <Point WireName="2:I2_f2" Position="445.996 276.804 0"/>
          <Point WireName="3:J2_j2" Position="267.205 265.091 0"/>
          <Point WireName="4:E3_e3" Position="583.839 353.2 0"/>
          <Point WireName="5:F3_j3" Position="370.583 342.392 0"/>
          <Point WireName="6:K3_k3" Position="200.667 330.05 0"/>
          <Point WireName="7:E4_e4" Position="579.823 419.088 0"/>
          <Point WireName="8:J4_f4" Position="400.119 410.367 0"/>
          <Point WireName="9:K4_k4" Position="195.049 396.588 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.47299"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.14086"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.43174"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.75541 3.43433"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-12.8907 1.88323"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-5.25178 2.19751"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-3.6303 0.199687"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="3.22894 3.59298"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-4.04861 1.74396"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-3.69763 -3.44139"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-13.5134 -1.20107"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-5.71724 -1.24649"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="440.402" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="440.401514"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="2" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="585.149 286.873 0"/>
          <Point WireName="2:I2_f2" Position="445.371 276.529 0"/>
          <Point WireName="3:J2_j2" Position="266.606 266.03 0"/>
          <Point WireName="4:E3_e3" Position="583.844 352.612 0"/>
          <Point WireName="5:F3_j3" Position="372.036 342.18 0"/>
          <Point WireName="6:K3_k3" Position="200.237 329.977 0"/>
          <Point WireName="7:E4_e4" Position="579.697 418.853 0"/>
          <Point WireName="8:J4_f4" Position="398.708 409.971 0"/>
          <Point WireName="9:K4_k4" Position="195.073 396.796 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.36041"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.14281"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.39742"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-5.02087 2.51256"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-11.12 0.819977"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-4.6056 2.31137"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-2.36038 -1.29335"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="4.36398 2.41694"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-3.21758 0.841693"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-2.54113 -4.59856"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-12.0325 -2.38176"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-4.41546 -1.8853"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="440.481" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="440.480857"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="3" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="584.834 287.134 0"/>
          <Point WireName="2:I2_f2" Position="444.308 276.851 0"/>
          <Point WireName="3:J2_j2" Position="266.604 267.262 0"/>
          <Point WireName="4:E3_e3" Position="583.744 351.95 0"/>
          <Point WireName="5:F3_j3" Position="373.58 343.075 0"/>
          <Point WireName="6:K3_k3" Position="200.207 330.915 0"/>
          <Point WireName="7:E4_e4" Position="579.774 418.534 0"/>
          <Point WireName="8:J4_f4" Position="396.855 410.187 0"/>
          <Point WireName="9:K4_k4" Position="195.356 398.215 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.37056"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.20409"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.52999"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-4.54223 1.84041"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-10.5618 0.254322"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-3.81221 2.59068"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-1.65745 -2.90559"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="5.54131 2.27313"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-2.44377 0.806307"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-1.65341 -5.883"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-11.8853 -3.06528"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-3.3202 -1.45571"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="440.558" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="440.558371"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="4" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="584.238 287.543 0"/>
          <Point WireName="2:I2_f2" Position="443.419 277.101 0"/>
          <Point WireName="3:J2_j2" Position="265.62 267.771 0"/>
          <Point WireName="4:E3_e3" Position="583.309 352.045 0"/>
          <Point WireName="5:F3_j3" Position="373.335 343.575 0"/>
          <Point WireName="6:K3_k3" Position="199.355 331.836 0"/>
          <Point WireName="7:E4_e4" Position="579.55 418.84 0"/>
          <Point WireName="8:J4_f4" Position="395.914 410.413 0"/>
          <Point WireName="9:K4_k4" Position="194.399 399.36 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.1524"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.996836"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.32727"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-4.9302 1.36548"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-9.92112 -0.313243"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-4.58697 2.1709"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-1.88631 -3.71457"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="3.683 1.7208"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-3.08635 0.768875"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-1.67231 -6.50167"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-10.7662 -3.66829"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-4.06896 -1.28944"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="440.636" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="440.636071"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="5" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="582.995 288.918 0"/>
          <Point WireName="2:I2_f2" Position="441.815 278.164 0"/>
          <Point WireName="3:J2_j2" Position="265.496 268.273 0"/>
          <Point WireName="4:E3_e3" Position="582.474 353.246 0"/>
          <Point WireName="5:F3_j3" Position="373.82 344.372 0"/>
          <Point WireName="6:K3_k3" Position="198.573 332.801 0"/>
          <Point WireName="7:E4_e4" Position="578.576 420.112 0"/>
          <Point WireName="8:J4_f4" Position="393.523 411.197 0"/>
          <Point WireName="9:K4_k4" Position="193.852 400.342 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.19922"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.06124"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.42393"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.38818 2.53343"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-11.0601 0.583552"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-4.92419 2.46098"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-2.93235 -2.7333"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="3.01843 2.23499"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-4.07943 1.50981"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-2.85452 -5.46183"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-12.4038 -3.0561"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-4.82461 -0.54406"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="440.715" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="440.715371"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="6" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="581.703 290.213 0"/>
          <Point WireName="2:I2_f2" Position="439.627 279.511 0"/>
          <Point WireName="3:J2_j2" Position="264.701 268.756 0"/>
          <Point WireName="4:E3_e3" Position="581.202 354.391 0"/>
          <Point WireName="5:F3_j3" Position="372.751 345.504 0"/>
          <Point WireName="6:K3_k3" Position="197.048 333.293 0"/>
          <Point WireName="7:E4_e4" Position="577.51 421.251 0"/>
          <Point WireName="8:J4_f4" Position="391.527 412.281 0"/>
          <Point WireName="9:K4_k4" Position="192.718 400.972 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.20048"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.907774"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.31294"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.69504 3.74969"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-11.2221 1.87134"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-4.72769 2.75418"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-3.22856 -1.68562"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="1.48 3.10268"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-4.62005 1.77125"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-2.95202 -4.43782"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-11.9544 -2.05468"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-4.98196 -0.162628"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="440.793" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="440.792943"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="7" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="580.64 289.726 0"/>
          <Point WireName="2:I2_f2" Position="437.828 279.21 0"/>
          <Point WireName="3:J2_j2" Position="264.391 269.013 0"/>
          <Point WireName="4:E3_e3" Position="580.086 354.007 0"/>
          <Point WireName="5:F3_j3" Position="372.72 345.685 0"/>
          <Point WireName="6:K3_k3" Position="196.807 333.983 0"/>
          <Point WireName="7:E4_e4" Position="576.776 420.706 0"/>
          <Point WireName="8:J4_f4" Position="389.958 412.284 0"/>
          <Point WireName="9:K4_k4" Position="192.403 401.842 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.23302"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.810452"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.25845"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-8.3831 2.90595"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-12.4863 1.18448"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-5.64952 2.41879"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-4.9983 -2.44523"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-0.809631 2.6465"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-5.49812 1.80183"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-4.36863 -5.37885"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-12.5614 -2.47395"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-5.96244 0.0288939"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="440.871" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="440.870814"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="8" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="580.902 289.695 0"/>
          <Point WireName="2:I2_f2" Position="435.988 278.899 0"/>
          <Point WireName="3:J2_j2" Position="263.627 269.616 0"/>
          <Point WireName="4:E3_e3" Position="580.171 354.046 0"/>
          <Point WireName="5:F3_j3" Position="375.46 345.881 0"/>
          <Point WireName="6:K3_k3" Position="195.739 335.15 0"/>
          <Point WireName="7:E4_e4" Position="578.192 420.39 0"/>
          <Point WireName="8:J4_f4" Position="388.818 412.682 0"/>
          <Point WireName="9:K4_k4" Position="191.314 403.05 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.31498"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.00769"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.19851"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-7.07953 1.22253"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-12.0428 -0.8379"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-5.35247 1.05483"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-3.89902 -4.09191"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="1.18209 0.838598"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-5.52692 0.906761"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-1.96564 -7.41194"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-10.8909 -3.85657"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-6.03975 -0.857082"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="440.948" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="440.947943"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="9" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="580.257 291.031 0"/>
          <Point WireName="2:I2_f2" Position="432.648 279.505 0"/>
          <Point WireName="3:J2_j2" Position="262.548 270.479 0"/>
          <Point WireName="4:E3_e3" Position="579.084 356.338 0"/>
          <Point WireName="5:F3_j3" Position="375.629 346.787 0"/>
          <Point WireName="6:K3_k3" Position="195.406 335.668 0"/>
          <Point WireName="7:E4_e4" Position="576.418 421.841 0"/>
          <Point WireName="8:J4_f4" Position="385.523 413.764 0"/>
          <Point WireName="9:K4_k4" Position="190.995 403.497 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.72599"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.03446"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.41622"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.34902 2.68512"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-13.6834 -0.0688716"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-5.05645 2.08116"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-3.59861 -1.68127"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="2.2787 1.85833"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-4.47581 1.58566"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-2.34117 -5.85186"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-12.3121 -2.61461"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-4.96297 -0.258364"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="441.026" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="441.026143"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="10" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="580.351 291.337 0"/>
          <Point WireName="2:I2_f2" Position="430.865 280.347 0"/>
          <Point WireName="3:J2_j2" Position="261.852 270.656 0"/>
          <Point WireName="4:E3_e3" Position="579.163 357.775 0"/>
          <Point WireName="5:F3_j3" Position="375.865 348.254 0"/>
          <Point WireName="6:K3_k3" Position="194.931 336.39 0"/>
          <Point WireName="7:E4_e4" Position="575.037 422.245 0"/>
          <Point WireName="8:J4_f4" Position="383.808 414.432 0"/>
          <Point WireName="9:K4_k4" Position="189.305 403.768 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.95533"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.06788"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.38646"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-7.2277 4.25703"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-16.134 2.08841"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-6.72983 3.59347"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-4.47645 1.01823"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="1.13325 4.60579"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-5.91221 3.65352"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-4.66398 -4.18892"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-14.538 -0.621596"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-7.59878 1.35442"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="441.105" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="441.105414"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="11" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="579.959 291.987 0"/>
          <Point WireName="2:I2_f2" Position="428.288 282.067 0"/>
          <Point WireName="3:J2_j2" Position="262.045 271.609 0"/>
          <Point WireName="4:E3_e3" Position="578.695 359.553 0"/>
          <Point WireName="5:F3_j3" Position="377.172 349.983 0"/>
          <Point WireName="6:K3_k3" Position="194.823 337.621 0"/>
          <Point WireName="7:E4_e4" Position="574.797 422.679 0"/>
          <Point WireName="8:J4_f4" Position="382.15 415.278 0"/>
          <Point WireName="9:K4_k4" Position="189.287 404.694 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.2332"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.10337"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.40359"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-7.03051 3.89143"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-17.1952 2.85213"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-5.94484 3.5324"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-4.33787 1.76754"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="1.75451 5.22588"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-5.41039 3.858"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-4.27847 -4.79654"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-14.2526 -0.734569"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-6.98873 1.23994"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="441.183" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="441.183343"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="12" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="579.57 293.064 0"/>
          <Point WireName="2:I2_f2" Position="426.766 282.758 0"/>
          <Point WireName="3:J2_j2" Position="261.729 273.578 0"/>
          <Point WireName="4:E3_e3" Position="578.445 360.336 0"/>
          <Point WireName="5:F3_j3" Position="378.289 350.847 0"/>
          <Point WireName="6:K3_k3" Position="193.837 339.139 0"/>
          <Point WireName="7:E4_e4" Position="572.318 423.685 0"/>
          <Point WireName="8:J4_f4" Position="379.076 416.331 0"/>
          <Point WireName="9:K4_k4" Position="188.917 405.969 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.44308"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.31079"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.61611"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.69024 4.39911"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-17.8504 2.95693"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-5.52689 4.87518"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-3.84976 1.9698"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="3.37029 5.45699"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-5.65207 4.72645"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-6.01128 -4.38357"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-16.3246 -0.291031"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-6.60669 1.8551"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="441.261" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="441.260543"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="13" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="579.688 294.138 0"/>
          <Point WireName="2:I2_f2" Position="425.946 284.814 0"/>
          <Point WireName="3:J2_j2" Position="260.827 276.187 0"/>
          <Point WireName="4:E3_e3" Position="577.543 361.397 0"/>
          <Point WireName="5:F3_j3" Position="379.076 352.915 0"/>
          <Point WireName="6:K3_k3" Position="193.092 340.837 0"/>
          <Point WireName="7:E4_e4" Position="571.951 426.428 0"/>
          <Point WireName="8:J4_f4" Position="375.932 418.209 0"/>
          <Point WireName="9:K4_k4" Position="187.732 407.727 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.20168"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.25912"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.6284"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.55991 5.1951"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-17.0637 4.69785"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-6.39482 6.90386"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-4.77063 2.72142"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="1.94408 6.88352"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-6.38972 5.75297"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-6.42788 -1.98011"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-17.238 1.2137"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-7.81533 2.91057"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="441.339" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="441.339114"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="14" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="579.258 295.071 0"/>
          <Point WireName="2:I2_f2" Position="425.34 286.165 0"/>
          <Point WireName="3:J2_j2" Position="260.942 277.293 0"/>
          <Point WireName="4:E3_e3" Position="577.992 362.047 0"/>
          <Point WireName="5:F3_j3" Position="380.513 354.179 0"/>
          <Point WireName="6:K3_k3" Position="193.058 341.997 0"/>
          <Point WireName="7:E4_e4" Position="572.238 428.493 0"/>
          <Point WireName="8:J4_f4" Position="374.412 419.382 0"/>
          <Point WireName="9:K4_k4" Position="187.487 409.01 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.92594"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.08587"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.45507"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-4.77271 6.00236"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-13.8103 5.99063"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-4.05536 7.81009"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-2.10096 3.22104"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="3.35873 7.81113"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-4.19449 6.67377"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-3.91651 -0.0897947"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-14.2198 2.3106"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-5.82735 3.92885"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="441.417" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="441.417243"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="15" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="578.666 295.998 0"/>
          <Point WireName="2:I2_f2" Position="424.786 286.52 0"/>
          <Point WireName="3:J2_j2" Position="260.766 277.472 0"/>
          <Point WireName="4:E3_e3" Position="577.57 362.999 0"/>
          <Point WireName="5:F3_j3" Position="380.661 354.841 0"/>
          <Point WireName="6:K3_k3" Position="192.911 342.614 0"/>
          <Point WireName="7:E4_e4" Position="571.547 430.102 0"/>
          <Point WireName="8:J4_f4" Position="373.282 420.185 0"/>
          <Point WireName="9:K4_k4" Position="187.288 409.902 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.79048"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.9623"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.38998"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-5.55986 5.16139"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-13.6592 4.54863"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-4.41455 6.03758"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-2.74029 2.38352"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="2.05575 6.49153"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-4.54422 5.28076"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-4.84704 -0.293237"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-14.2907 1.27294"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-6.25081 2.78894"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="441.495" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="441.495314"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="16" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="577.131 296.813 0"/>
          <Point WireName="2:I2_f2" Position="422.217 286.226 0"/>
          <Point WireName="3:J2_j2" Position="259.594 277.62 0"/>
          <Point WireName="4:E3_e3" Position="576.71 364.504 0"/>
          <Point WireName="5:F3_j3" Position="381.352 355.879 0"/>
          <Point WireName="6:K3_k3" Position="192.192 342.649 0"/>
          <Point WireName="7:E4_e4" Position="571.43 431.041 0"/>
          <Point WireName="8:J4_f4" Position="370.428 421.135 0"/>
          <Point WireName="9:K4_k4" Position="187.034 410.434 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.71671"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.862509"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.40205"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.33212 5.52909"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-13.7804 3.83776"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-4.80886 5.58377"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-2.83691 3.4023"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="1.18214 6.80487"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-4.48305 4.64476"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-4.2004 0.1216"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-13.9418 1.75422"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-5.72413 2.61293"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="441.576" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="441.576086"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="17" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="576.165 296.965 0"/>
          <Point WireName="2:I2_f2" Position="421.23 285.259 0"/>
          <Point WireName="3:J2_j2" Position="259.168 278.052 0"/>
          <Point WireName="4:E3_e3" Position="576.487 364.359 0"/>
          <Point WireName="5:F3_j3" Position="383.392 356.156 0"/>
          <Point WireName="6:K3_k3" Position="192.064 343.131 0"/>
          <Point WireName="7:E4_e4" Position="570.19 430.572 0"/>
          <Point WireName="8:J4_f4" Position="368.762 421.171 0"/>
          <Point WireName="9:K4_k4" Position="186.931 411.357 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.54934"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.90837"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.2981"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-7.86672 5.13306"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-13.9429 2.36724"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-5.79462 5.38375"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-3.62768 2.68887"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="0.76411 6.3475"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-5.16701 4.4573"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-6.00643 -0.93562"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-14.2086 1.26842"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-6.38243 2.84499"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="441.654" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="441.653929"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="18" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="576.15 298.46 0"/>
          <Point WireName="2:I2_f2" Position="417.889 285.267 0"/>
          <Point WireName="3:J2_j2" Position="258.49 277.711 0"/>
          <Point WireName="4:E3_e3" Position="575.941 365.721 0"/>
          <Point WireName="5:F3_j3" Position="385.398 356.708 0"/>
          <Point WireName="6:K3_k3" Position="191.363 342.694 0"/>
          <Point WireName="7:E4_e4" Position="570.035 431.084 0"/>
          <Point WireName="8:J4_f4" Position="367.52 421.523 0"/>
          <Point WireName="9:K4_k4" Position="186.054 411.671 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.98486"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.07451"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.23101"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-7.99348 4.74162"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-16.4062 0.496981"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-6.5732 3.04664"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-4.28461 2.13777"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="1.29091 4.83576"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-5.96662 1.97501"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-6.27295 -2.36427"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-14.1093 -0.30031"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-7.35797 1.08722"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="441.732" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="441.732271"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="19" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="575.307 298.93 0"/>
          <Point WireName="2:I2_f2" Position="411.762 285.707 0"/>
          <Point WireName="3:J2_j2" Position="257.563 279.069 0"/>
          <Point WireName="4:E3_e3" Position="574.225 365.98 0"/>
          <Point WireName="5:F3_j3" Position="385.265 357.722 0"/>
          <Point WireName="6:K3_k3" Position="188.986 344.889 0"/>
          <Point WireName="7:E4_e4" Position="569.104 430.788 0"/>
          <Point WireName="8:J4_f4" Position="364.135 422.483 0"/>
          <Point WireName="9:K4_k4" Position="183.931 412.977 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.70735"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.02585"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.16441"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-7.7372 3.33484"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-19.6788 -0.876886"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-6.38743 2.44024"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-4.8855 0.490842"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-0.118244 3.7471"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-7.21242 2.15967"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-6.0733 -4.5961"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-13.8592 -1.18108"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-8.33421 0.352905"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="441.81" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="441.809786"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="20" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="575.19 299.057 0"/>
          <Point WireName="2:I2_f2" Position="408.571 287.08 0"/>
          <Point WireName="3:J2_j2" Position="255.827 280.38 0"/>
          <Point WireName="4:E3_e3" Position="573.125 366.058 0"/>
          <Point WireName="5:F3_j3" Position="386.414 359.027 0"/>
          <Point WireName="6:K3_k3" Position="186.125 346.528 0"/>
          <Point WireName="7:E4_e4" Position="568.373 430.581 0"/>
          <Point WireName="8:J4_f4" Position="358.112 423.686 0"/>
          <Point WireName="9:K4_k4" Position="181.898 413.732 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="3.01534"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.3989"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.69982"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-8.00589 3.25005"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-22.3998 0.319878"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-8.26987 3.53799"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-6.12373 0.346496"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="0.0433185 4.77878"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-10.2051 3.57329"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-6.92791 -5.03518"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-19.1113 -0.158425"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-10.4843 0.872315"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="441.887" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="441.886843"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="21" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="572.065 300.439 0"/>
          <Point WireName="2:I2_f2" Position="405.694 288.225 0"/>
          <Point WireName="3:J2_j2" Position="253.663 281.808 0"/>
          <Point WireName="4:E3_e3" Position="570.93 367.244 0"/>
          <Point WireName="5:F3_j3" Position="387.003 360.225 0"/>
          <Point WireName="6:K3_k3" Position="184.128 347.2 0"/>
          <Point WireName="7:E4_e4" Position="566.221 432.492 0"/>
          <Point WireName="8:J4_f4" Position="352.391 424.78 0"/>
          <Point WireName="9:K4_k4" Position="180.198 414.375 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.8183"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.53989"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.98782"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-9.9406 3.11921"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-22.6962 -0.0212578"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-9.23316 3.33695"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-7.13605 0.00176052"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-0.0440051 4.26563"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-11.0075 2.57658"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-7.90524 -4.67178"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-21.7168 -0.569408"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-10.9969 -0.170911"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="441.965" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="441.965243"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="22" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="569.926 301.254 0"/>
          <Point WireName="2:I2_f2" Position="403.693 289.128 0"/>
          <Point WireName="3:J2_j2" Position="251.06 282.942 0"/>
          <Point WireName="4:E3_e3" Position="569.332 367.943 0"/>
          <Point WireName="5:F3_j3" Position="385.885 360.815 0"/>
          <Point WireName="6:K3_k3" Position="181.23 348.322 0"/>
          <Point WireName="7:E4_e4" Position="563.936 433.909 0"/>
          <Point WireName="8:J4_f4" Position="349.82 425.327 0"/>
          <Point WireName="9:K4_k4" Position="177.641 415.394 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.56894"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.57979"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.88227"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-12.5691 3.75535"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-24.0179 0.721208"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-12.3201 4.18833"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-9.24068 0.513724"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-3.21228 4.51494"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-14.4032 3.38676"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-10.7134 -3.45053"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-23.2149 -0.189711"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-14.069 0.528192"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="442.043" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="442.043300"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="23" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="566.331 302.884 0"/>
          <Point WireName="2:I2_f2" Position="402.206 290.814 0"/>
          <Point WireName="3:J2_j2" Position="249.197 283.966 0"/>
          <Point WireName="4:E3_e3" Position="566.644 370.072 0"/>
          <Point WireName="5:F3_j3" Position="385.7 362.861 0"/>
          <Point WireName="6:K3_k3" Position="179.326 349.376 0"/>
          <Point WireName="7:E4_e4" Position="560.708 436.268 0"/>
          <Point WireName="8:J4_f4" Position="346.848 426.78 0"/>
          <Point WireName="9:K4_k4" Position="175.496 416.456 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.18928"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.73709"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.80429"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-15.1005 5.40842"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-23.4503 2.4823"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-13.1195 5.22097"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-10.8706 2.6575"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-3.65267 6.48996"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-15.2504 4.43785"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-12.8897 -1.08695"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-23.7832 1.33907"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-15.1631 1.57822"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="442.121" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="442.121300"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="24" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="563.541 304.502 0"/>
          <Point WireName="2:I2_f2" Position="400.299 292.756 0"/>
          <Point WireName="3:J2_j2" Position="247.958 286.12 0"/>
          <Point WireName="4:E3_e3" Position="564.337 372.154 0"/>
          <Point WireName="5:F3_j3" Position="384.672 364.94 0"/>
          <Point WireName="6:K3_k3" Position="177.955 351.255 0"/>
          <Point WireName="7:E4_e4" Position="559.027 438.068 0"/>
          <Point WireName="8:J4_f4" Position="344.584 428.841 0"/>
          <Point WireName="9:K4_k4" Position="174.407 418.401 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.87854"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.59098"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.60643"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-16.3842 6.85468"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-22.0592 4.37087"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-12.8563 7.22999"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-11.6716 4.54853"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-5.56096 8.25385"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-15.1205 6.15807"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-13.0654 0.503175"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-22.0852 3.35071"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-14.7518 3.34557"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="442.199" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="442.198557"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="25" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="563.288 305.986 0"/>
          <Point WireName="2:I2_f2" Position="398.794 294.272 0"/>
          <Point WireName="3:J2_j2" Position="246.822 287.615 0"/>
          <Point WireName="4:E3_e3" Position="563.251 374.176 0"/>
          <Point WireName="5:F3_j3" Position="383.869 366.654 0"/>
          <Point WireName="6:K3_k3" Position="177.296 352.849 0"/>
          <Point WireName="7:E4_e4" Position="557.86 439.906 0"/>
          <Point WireName="8:J4_f4" Position="342.826 430.378 0"/>
          <Point WireName="9:K4_k4" Position="173.695 419.825 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.5979"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.29892"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.32712"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-14.9343 7.77525"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-19.5487 5.50868"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-12.2977 8.26165"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-11.0378 5.9747"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-7.74538 9.2481"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-14.0695 7.27754"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-12.4961 1.71508"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-18.9049 4.51599"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-13.7381 4.26303"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="442.277" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="442.276714"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="26" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="562.571 307.391 0"/>
          <Point WireName="2:I2_f2" Position="398.003 295.315 0"/>
          <Point WireName="3:J2_j2" Position="246.057 288.265 0"/>
          <Point WireName="4:E3_e3" Position="562.98 375.407 0"/>
          <Point WireName="5:F3_j3" Position="384.259 367.876 0"/>
          <Point WireName="6:K3_k3" Position="177.544 353.961 0"/>
          <Point WireName="7:E4_e4" Position="557.393 441.274 0"/>
          <Point WireName="8:J4_f4" Position="341.91 431.436 0"/>
          <Point WireName="9:K4_k4" Position="173.766 420.457 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.37533"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.14649"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.16313"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-15.0335 7.47916"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-17.9983 5.0487"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-12.4589 7.39896"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-10.6645 5.48614"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-9.02439 8.72061"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-13.1941 6.89463"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-12.2914 1.3439"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-16.7845 4.0994"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-13.0125 3.38129"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="442.355" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="442.354729"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="27" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="562.757 308.114 0"/>
          <Point WireName="2:I2_f2" Position="398.233 295.54 0"/>
          <Point WireName="3:J2_j2" Position="246.722 288.224 0"/>
          <Point WireName="4:E3_e3" Position="563.128 376.291 0"/>
          <Point WireName="5:F3_j3" Position="385.671 368.022 0"/>
          <Point WireName="6:K3_k3" Position="178.307 354.083 0"/>
          <Point WireName="7:E4_e4" Position="557.299 442.007 0"/>
          <Point WireName="8:J4_f4" Position="342.477 431.503 0"/>
          <Point WireName="9:K4_k4" Position="174.025 420.394 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.20279"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.04747"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.0151"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-14.6572 7.19233"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-16.2085 4.40905"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-11.6112 6.47125"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-10.3042 5.3464"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-9.23668 7.80164"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-12.2278 6.1405"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-12.1507 1.03871"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-14.0992 3.32369"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-12.5274 2.4287"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="442.432" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="442.432200"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="28" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="563.219 307.761 0"/>
          <Point WireName="2:I2_f2" Position="398.777 295.241 0"/>
          <Point WireName="3:J2_j2" Position="246.375 288.374 0"/>
          <Point WireName="4:E3_e3" Position="563.68 375.979 0"/>
          <Point WireName="5:F3_j3" Position="385.906 367.809 0"/>
          <Point WireName="6:K3_k3" Position="177.945 354.286 0"/>
          <Point WireName="7:E4_e4" Position="557.725 441.645 0"/>
          <Point WireName="8:J4_f4" Position="342.458 431.385 0"/>
          <Point WireName="9:K4_k4" Position="174.066 420.55 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.878035"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.769397"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.756657"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-11.6214 4.74539"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-12.1302 2.126"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-9.38751 4.62832"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-7.1503 2.92483"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-7.70169 5.45715"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-9.99204 4.35612"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-9.09574 -1.44836"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-10.131 1.22937"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-9.86139 0.580429"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="442.509" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="442.509486"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="29" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="563.022 307.67 0"/>
          <Point WireName="2:I2_f2" Position="399.066 294.581 0"/>
          <Point WireName="3:J2_j2" Position="247.123 287.318 0"/>
          <Point WireName="4:E3_e3" Position="563.748 375.782 0"/>
          <Point WireName="5:F3_j3" Position="386.445 367.083 0"/>
          <Point WireName="6:K3_k3" Position="178.419 353.532 0"/>
          <Point WireName="7:E4_e4" Position="557.948 441.533 0"/>
          <Point WireName="8:J4_f4" Position="343.053 430.559 0"/>
          <Point WireName="9:K4_k4" Position="174.483 419.822 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.644181"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.573187"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.568847"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-9.66623 4.25256"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-8.90398 1.2116"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-6.49629 3.3635"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-4.88608 2.31709"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-6.03319 4.36352"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-7.33199 3.42268"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-6.63235 -1.98059"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-6.19154 0.180622"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-7.21329 -0.335508"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="442.589" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="442.588771"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="30" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="563.274 306.92 0"/>
          <Point WireName="2:I2_f2" Position="400.713 293.859 0"/>
          <Point WireName="3:J2_j2" Position="249.853 286.439 0"/>
          <Point WireName="4:E3_e3" Position="564.127 375.092 0"/>
          <Point WireName="5:F3_j3" Position="387.731 366.174 0"/>
          <Point WireName="6:K3_k3" Position="182.519 352.716 0"/>
          <Point WireName="7:E4_e4" Position="558.322 440.715 0"/>
          <Point WireName="8:J4_f4" Position="345.029 429.696 0"/>
          <Point WireName="9:K4_k4" Position="178.81 418.774 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.493234"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.391343"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.330459"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-9.01407 2.69981"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-6.78904 -0.256221"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-3.36814 1.78484"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-4.07845 0.821085"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-4.42082 2.6988"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-2.80616 1.92459"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-5.80146 -3.60665"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-3.63873 -1.41334"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-2.43326 -2.06869"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="442.667" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="442.666914"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="31" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="567.934 304.934 0"/>
          <Point WireName="2:I2_f2" Position="403.726 293.034 0"/>
          <Point WireName="3:J2_j2" Position="252.69 285.723 0"/>
          <Point WireName="4:E3_e3" Position="568.152 373.251 0"/>
          <Point WireName="5:F3_j3" Position="391.288 365.291 0"/>
          <Point WireName="6:K3_k3" Position="185.823 352.042 0"/>
          <Point WireName="7:E4_e4" Position="562.914 438.786 0"/>
          <Point WireName="8:J4_f4" Position="348.001 429.003 0"/>
          <Point WireName="9:K4_k4" Position="182.029 418.146 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.365597"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.246072"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.263881"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-4.02731 -0.867716"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-3.05798 -2.59907"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-0.20466 -0.436416"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="0.301024 -2.60531"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-1.03769 0.240233"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="0.851467 -0.243016"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-0.827248 -7.12462"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="0.277194 -3.60941"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="1.16748 -4.19326"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="442.745" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="442.745100"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="32" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="570.353 302.763 0"/>
          <Point WireName="2:I2_f2" Position="404.544 291.299 0"/>
          <Point WireName="3:J2_j2" Position="253.569 283.582 0"/>
          <Point WireName="4:E3_e3" Position="570.559 371.086 0"/>
          <Point WireName="5:F3_j3" Position="391.74 363.647 0"/>
          <Point WireName="6:K3_k3" Position="185.429 349.243 0"/>
          <Point WireName="7:E4_e4" Position="565.361 436.793 0"/>
          <Point WireName="8:J4_f4" Position="348.707 427.275 0"/>
          <Point WireName="9:K4_k4" Position="181.679 415.61 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.424258"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.549436"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.431293"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-0.466146 -3.13494"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-0.163652 -4.36867"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="1.82025 -2.66531"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="3.8632 -4.8712"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-0.666451 -1.57693"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="1.61778 -3.13482"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="2.78863 -9.22468"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="3.44186 -5.36007"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="1.99157 -6.82722"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="442.822" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="442.822157"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="33" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="571.123 300.109 0"/>
          <Point WireName="2:I2_f2" Position="404.608 288.52 0"/>
          <Point WireName="3:J2_j2" Position="253.468 280.732 0"/>
          <Point WireName="4:E3_e3" Position="570.724 367.937 0"/>
          <Point WireName="5:F3_j3" Position="389.856 360.491 0"/>
          <Point WireName="6:K3_k3" Position="184.908 345.936 0"/>
          <Point WireName="7:E4_e4" Position="565.776 433.877 0"/>
          <Point WireName="8:J4_f4" Position="349.66 424.193 0"/>
          <Point WireName="9:K4_k4" Position="181.12 412.467 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.734788"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.845888"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.760108"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="0.609107 -7.20047"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="0.286074 -8.57456"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="2.02983 -6.96479"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="4.33535 -9.43467"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-2.34776 -6.17366"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="1.41071 -7.90018"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="3.51314 -13.5557"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="4.83366 -9.87493"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="1.74828 -11.4313"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="442.9" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="442.899971"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="34" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="570.846 297.917 0"/>
          <Point WireName="2:I2_f2" Position="405.638 284.517 0"/>
          <Point WireName="3:J2_j2" Position="254.963 276.807 0"/>
          <Point WireName="4:E3_e3" Position="570.664 365.007 0"/>
          <Point WireName="5:F3_j3" Position="388.649 356.385 0"/>
          <Point WireName="6:K3_k3" Position="186.189 342.416 0"/>
          <Point WireName="7:E4_e4" Position="565.154 431.283 0"/>
          <Point WireName="8:J4_f4" Position="352.648 420.359 0"/>
          <Point WireName="9:K4_k4" Position="182.34 408.857 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.990211"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.18097"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.1385"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="0.385666 -9.2395"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="1.3822 -12.4694"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="3.58851 -10.8238"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="4.32852 -12.2145"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-3.51537 -10.1791"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="2.75713 -11.3755"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="2.94294 -16.0039"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="7.92671 -13.6196"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="3.03216 -14.999"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="442.978" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="442.978457"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="35" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="572.678 294.39 0"/>
          <Point WireName="2:I2_f2" Position="407.471 281.736 0"/>
          <Point WireName="3:J2_j2" Position="257.173 274.878 0"/>
          <Point WireName="4:E3_e3" Position="571.581 361.034 0"/>
          <Point WireName="5:F3_j3" Position="389.065 353.703 0"/>
          <Point WireName="6:K3_k3" Position="188.539 341.201 0"/>
          <Point WireName="7:E4_e4" Position="565.87 427.01 0"/>
          <Point WireName="8:J4_f4" Position="356.239 418.153 0"/>
          <Point WireName="9:K4_k4" Position="184.499 407.945 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.21017"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.45693"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.46319"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="2.13836 -12.5338"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="3.35717 -15.0993"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="5.73494 -12.7018"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="5.14516 -15.9643"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-3.48784 -12.7542"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="5.02601 -12.5851"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="3.53924 -20.0625"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="11.7467 -15.7141"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="5.09075 -15.9155"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="443.056" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="443.055914"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="36" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="575.682 291.919 0"/>
          <Point WireName="2:I2_f2" Position="409.885 279.478 0"/>
          <Point WireName="3:J2_j2" Position="258.605 272.359 0"/>
          <Point WireName="4:E3_e3" Position="574.505 358.857 0"/>
          <Point WireName="5:F3_j3" Position="389.561 351.566 0"/>
          <Point WireName="6:K3_k3" Position="190.277 338.825 0"/>
          <Point WireName="7:E4_e4" Position="570.583 423.302 0"/>
          <Point WireName="8:J4_f4" Position="360.233 416.127 0"/>
          <Point WireName="9:K4_k4" Position="185.97 405.835 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.31602"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.85519"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.76633"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="1.77597 -15.0155"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="3.12002 -17.6634"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="3.84352 -15.8771"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="4.60304 -18.183"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-7.39055 -15.3413"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.34869 -15.7765"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="4.68451 -23.8439"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="13.255 -18.1924"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="3.045 -18.8722"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="443.135" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="443.134900"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="37" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="577.226 290.089 0"/>
          <Point WireName="2:I2_f2" Position="411.568 277.511 0"/>
          <Point WireName="3:J2_j2" Position="260.145 271.519 0"/>
          <Point WireName="4:E3_e3" Position="576.002 356.817 0"/>
          <Point WireName="5:F3_j3" Position="390.405 349.784 0"/>
          <Point WireName="6:K3_k3" Position="192.077 337.974 0"/>
          <Point WireName="7:E4_e4" Position="571.566 421.02 0"/>
          <Point WireName="8:J4_f4" Position="363.108 414.521 0"/>
          <Point WireName="9:K4_k4" Position="187.745 405.284 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.38693"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.96005"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.92838"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="1.90068 -15.4862"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="3.26962 -18.5857"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="4.00226 -15.9419"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="4.58543 -18.8808"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-7.88842 -16.0894"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.67847 -15.9873"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="4.05827 -24.801"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="14.4326 -18.88"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="3.25566 -18.7999"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="443.214" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="443.214086"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="38" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="578.607 288.999 0"/>
          <Point WireName="2:I2_f2" Position="412.905 276.777 0"/>
          <Point WireName="3:J2_j2" Position="261.051 270.983 0"/>
          <Point WireName="4:E3_e3" Position="577.737 355.464 0"/>
          <Point WireName="5:F3_j3" Position="392.998 349.081 0"/>
          <Point WireName="6:K3_k3" Position="193.149 337.376 0"/>
          <Point WireName="7:E4_e4" Position="573.717 419.813 0"/>
          <Point WireName="8:J4_f4" Position="362.51 413.628 0"/>
          <Point WireName="9:K4_k4" Position="189.069 404.347 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.32145"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.64817"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.5555"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="2.43047 -14.3239"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="2.96522 -17.181"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="4.06146 -14.3578"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="5.43742 -17.9693"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-5.11257 -14.539"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.87377 -14.479"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="5.29525 -23.7293"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="11.8042 -17.6497"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="3.67236 -17.617"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="443.292" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="443.292129"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="39" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="579.494 288.073 0"/>
          <Point WireName="2:I2_f2" Position="414.139 276.081 0"/>
          <Point WireName="3:J2_j2" Position="262.929 270.32 0"/>
          <Point WireName="4:E3_e3" Position="578.8 354.472 0"/>
          <Point WireName="5:F3_j3" Position="395.601 348.091 0"/>
          <Point WireName="6:K3_k3" Position="194.947 336.601 0"/>
          <Point WireName="7:E4_e4" Position="574.597 419.282 0"/>
          <Point WireName="8:J4_f4" Position="363.189 412.769 0"/>
          <Point WireName="9:K4_k4" Position="190.841 403.42 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.29974"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.43713"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.41286"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="3.79588 -12.9934"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="4.21898 -15.6751"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="6.41398 -12.8218"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="6.94919 -16.6769"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-1.41053 -13.2399"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="6.11604 -13.0391"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="6.59297 -21.951"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="12.1557 -16.2792"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="5.85622 -16.303"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="443.371" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="443.370643"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="40" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="580.377 287.008 0"/>
          <Point WireName="2:I2_f2" Position="414.897 275.136 0"/>
          <Point WireName="3:J2_j2" Position="263.768 269.409 0"/>
          <Point WireName="4:E3_e3" Position="580.098 353.201 0"/>
          <Point WireName="5:F3_j3" Position="396.987 347.24 0"/>
          <Point WireName="6:K3_k3" Position="196.299 335.394 0"/>
          <Point WireName="7:E4_e4" Position="575.098 418.402 0"/>
          <Point WireName="8:J4_f4" Position="363.504 411.799 0"/>
          <Point WireName="9:K4_k4" Position="192.377 402.126 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.34821"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.03566"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.07014"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="2.94072 -10.4036"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="1.18633 -13.1"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="5.50276 -10.1161"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="6.46065 -14.2416"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="0.973793 -10.2491"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="5.66648 -10.5854"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="5.25883 -19.0721"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="7.63014 -13.6849"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="5.54189 -13.8848"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="443.448" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="443.448014"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="41" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="582.055 284.954 0"/>
          <Point WireName="2:I2_f2" Position="416.541 273.079 0"/>
          <Point WireName="3:J2_j2" Position="264.726 267.854 0"/>
          <Point WireName="4:E3_e3" Position="581.736 351.221 0"/>
          <Point WireName="5:F3_j3" Position="398.158 345.143 0"/>
          <Point WireName="6:K3_k3" Position="197.058 333.995 0"/>
          <Point WireName="7:E4_e4" Position="577.021 416.57 0"/>
          <Point WireName="8:J4_f4" Position="364.811 409.768 0"/>
          <Point WireName="9:K4_k4" Position="192.957 400.843 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.44151"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.824539"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.983404"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="3.30208 -8.81868"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="0.0512879 -11.7735"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="5.1566 -8.37248"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="6.70227 -12.5564"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="2.74115 -8.76101"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="5.04543 -8.72843"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="5.70713 -17.2132"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="5.37783 -12.3682"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="4.66335 -11.8859"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="443.526" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="443.526057"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="42" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="581.617 284.111 0"/>
          <Point WireName="2:I2_f2" Position="416.549 272.25 0"/>
          <Point WireName="3:J2_j2" Position="264.362 267.164 0"/>
          <Point WireName="4:E3_e3" Position="581.829 350.551 0"/>
          <Point WireName="5:F3_j3" Position="399.073 344.237 0"/>
          <Point WireName="6:K3_k3" Position="196.55 333.437 0"/>
          <Point WireName="7:E4_e4" Position="577.18 415.868 0"/>
          <Point WireName="8:J4_f4" Position="364.261 408.778 0"/>
          <Point WireName="9:K4_k4" Position="192.758 400.348 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.42556"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.603984"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.94678"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="0.967692 -7.41909"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-2.75363 -10.5436"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="2.90955 -7.08269"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="4.84537 -10.9677"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="2.96346 -7.48813"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="2.602 -7.34145"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="3.86153 -15.6387"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="1.5175 -11.3265"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="2.47446 -10.4191"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="443.605" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="443.604586"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="43" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="580.407 283.512 0"/>
          <Point WireName="2:I2_f2" Position="415.543 273.022 0"/>
          <Point WireName="3:J2_j2" Position="263.524 266.817 0"/>
          <Point WireName="4:E3_e3" Position="581.09 350.711 0"/>
          <Point WireName="5:F3_j3" Position="400.085 345.005 0"/>
          <Point WireName="6:K3_k3" Position="196.54 333.339 0"/>
          <Point WireName="7:E4_e4" Position="575.957 416.807 0"/>
          <Point WireName="8:J4_f4" Position="362.045 409.088 0"/>
          <Point WireName="9:K4_k4" Position="192.542 400.074 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.3049"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.493666"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.960776"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-0.706983 -6.41343"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-4.33719 -8.29372"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="1.6195 -6.06197"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="3.59968 -9.20306"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="3.63234 -5.24174"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="2.1008 -6.11969"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="2.09073 -13.0963"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-1.39671 -9.57848"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="1.72656 -9.37319"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="443.682" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="443.682386"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="44" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="579.858 282.99 0"/>
          <Point WireName="2:I2_f2" Position="414.529 273.246 0"/>
          <Point WireName="3:J2_j2" Position="262.172 267.13 0"/>
          <Point WireName="4:E3_e3" Position="580.539 351.008 0"/>
          <Point WireName="5:F3_j3" Position="401.076 345.305 0"/>
          <Point WireName="6:K3_k3" Position="195.836 334.269 0"/>
          <Point WireName="7:E4_e4" Position="575.226 417.149 0"/>
          <Point WireName="8:J4_f4" Position="360.281 409.316 0"/>
          <Point WireName="9:K4_k4" Position="191.961 400.619 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.29207"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.616945"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.06275"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-1.50545 -6.97037"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-5.53417 -8.21242"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="0.0304307 -6.00384"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="2.76224 -8.94947"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="4.25104 -5.11458"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="1.12497 -5.49634"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="1.03603 -12.8059"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-3.36577 -9.54053"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="0.836871 -9.1435"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="443.76" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="443.759914"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="45" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="579.514 283.618 0"/>
          <Point WireName="2:I2_f2" Position="413.129 273.592 0"/>
          <Point WireName="3:J2_j2" Position="261.487 268.245 0"/>
          <Point WireName="4:E3_e3" Position="580.159 351.927 0"/>
          <Point WireName="5:F3_j3" Position="402.141 345.689 0"/>
          <Point WireName="6:K3_k3" Position="195.534 334.817 0"/>
          <Point WireName="7:E4_e4" Position="575.475 417.732 0"/>
          <Point WireName="8:J4_f4" Position="358.076 409.695 0"/>
          <Point WireName="9:K4_k4" Position="191.812 401.687 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.16868"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.470249"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.02461"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-3.09317 -3.53753"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-7.24769 -5.20124"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-1.87743 -2.45515"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.07679 -5.23321"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="2.80433 -2.20611"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-0.456156 -2.59668"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-0.0815061 -9.4334"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-5.66057 -6.55264"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-0.653176 -5.73188"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="443.839" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="443.838886"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="46" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="580 285.139 0"/>
          <Point WireName="2:I2_f2" Position="410.345 274.296 0"/>
          <Point WireName="3:J2_j2" Position="262.045 269.286 0"/>
          <Point WireName="4:E3_e3" Position="579.983 352.95 0"/>
          <Point WireName="5:F3_j3" Position="404.463 346.834 0"/>
          <Point WireName="6:K3_k3" Position="195.97 334.267 0"/>
          <Point WireName="7:E4_e4" Position="575.904 418.57 0"/>
          <Point WireName="8:J4_f4" Position="355.965 410.354 0"/>
          <Point WireName="9:K4_k4" Position="190.183 402.847 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.76667"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.747309"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.15283"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.166 -0.451217"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-13.4039 -3.06585"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-4.86492 -0.130816"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-2.71059 -2.64962"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="1.28345 0.328647"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-3.61601 -1.92381"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-3.31627 -7.03889"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-11.1788 -4.51079"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-5.9301 -3.35254"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="443.917" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="443.916529"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="47" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="580.203 285.203 0"/>
          <Point WireName="2:I2_f2" Position="408.799 274.96 0"/>
          <Point WireName="3:J2_j2" Position="262.719 270.057 0"/>
          <Point WireName="4:E3_e3" Position="580.545 352.508 0"/>
          <Point WireName="5:F3_j3" Position="406.006 347.333 0"/>
          <Point WireName="6:K3_k3" Position="196.647 334.309 0"/>
          <Point WireName="7:E4_e4" Position="576.369 418.265 0"/>
          <Point WireName="8:J4_f4" Position="353.102 410.769 0"/>
          <Point WireName="9:K4_k4" Position="190.551 403.845 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.14282"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.882488"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.59348"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.22137 0.765335"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-15.2964 -1.33454"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-4.43988 1.6345"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-2.43175 -1.94133"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="2.66654 1.89518"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-3.21136 -0.921584"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-3.16129 -6.19471"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-14.4603 -3.05744"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-5.86014 -1.39637"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="443.995" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="443.994643"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="48" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="580.548 285.584 0"/>
          <Point WireName="2:I2_f2" Position="407.341 275.179 0"/>
          <Point WireName="3:J2_j2" Position="263.579 269.836 0"/>
          <Point WireName="4:E3_e3" Position="580.894 352.753 0"/>
          <Point WireName="5:F3_j3" Position="407.682 347.228 0"/>
          <Point WireName="6:K3_k3" Position="197.726 333.582 0"/>
          <Point WireName="7:E4_e4" Position="577.282 418.482 0"/>
          <Point WireName="8:J4_f4" Position="351.756 410.028 0"/>
          <Point WireName="9:K4_k4" Position="191.479 403.921 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.27609"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.770426"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.6516"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.74793 2.26498"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-16.3016 -0.00537129"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-4.44499 2.38744"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-2.97982 -0.594846"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="1.68979 2.72187"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-3.02187 -0.721486"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-3.17063 -4.89507"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-14.8927 -2.72099"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-5.84672 -0.411848"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="444.074" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="444.073686"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="49" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="581.921 284.937 0"/>
          <Point WireName="2:I2_f2" Position="407.378 274.968 0"/>
          <Point WireName="3:J2_j2" Position="264.856 269.057 0"/>
          <Point WireName="4:E3_e3" Position="582.963 352.246 0"/>
          <Point WireName="5:F3_j3" Position="410.573 347.326 0"/>
          <Point WireName="6:K3_k3" Position="199.079 332.999 0"/>
          <Point WireName="7:E4_e4" Position="577.998 418.272 0"/>
          <Point WireName="8:J4_f4" Position="350.355 409.307 0"/>
          <Point WireName="9:K4_k4" Position="193.174 403.754 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.2822"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.70274"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.79789"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.00974 2.72892"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-15.7788 0.933661"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-3.80076 2.68671"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-1.5479 -0.0169807"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="2.42852 3.81135"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-2.30333 -0.260074"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-3.09374 -4.04694"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-15.3318 -2.3271"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-4.78867 0.439425"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="444.152" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="444.152000"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="50" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="583.025 283.907 0"/>
          <Point WireName="2:I2_f2" Position="407.482 274.957 0"/>
          <Point WireName="3:J2_j2" Position="265.453 268.891 0"/>
          <Point WireName="4:E3_e3" Position="584.054 351.503 0"/>
          <Point WireName="5:F3_j3" Position="412.012 347.255 0"/>
          <Point WireName="6:K3_k3" Position="199.318 333.372 0"/>
          <Point WireName="7:E4_e4" Position="578.849 417.449 0"/>
          <Point WireName="8:J4_f4" Position="348.577 409.172 0"/>
          <Point WireName="9:K4_k4" Position="193.2 404.315 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.19014"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.587345"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.8834"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-3.83776 1.75332"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-13.5411 0.997472"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-2.12668 2.51264"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="0.614921 -0.717973"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="3.52891 3.67804"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-0.981415 0.0813389"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-1.16617 -4.83999"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-14.5398 -2.40013"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-3.67594 0.956876"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="444.231" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="444.231014"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="51" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="583.272 283.322 0"/>
          <Point WireName="2:I2_f2" Position="407.748 273.681 0"/>
          <Point WireName="3:J2_j2" Position="266.144 268.366 0"/>
          <Point WireName="4:E3_e3" Position="584.387 350.896 0"/>
          <Point WireName="5:F3_j3" Position="412.831 345.859 0"/>
          <Point WireName="6:K3_k3" Position="199.705 333.866 0"/>
          <Point WireName="7:E4_e4" Position="578.946 416.552 0"/>
          <Point WireName="8:J4_f4" Position="348.924 408.344 0"/>
          <Point WireName="9:K4_k4" Position="192.799 405.23 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.10664"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.465323"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.67024"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-3.05861 -0.625649"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-11.8177 -2.05169"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-0.893731 0.146298"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.49198 -3.14402"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="3.64412 0.375454"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-0.0383839 -1.30138"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-0.513157 -7.58094"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-12.2745 -5.03815"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-3.50916 -0.0305687"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="444.309" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="444.308700"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="52" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="582.746 284.341 0"/>
          <Point WireName="2:I2_f2" Position="405.625 274.231 0"/>
          <Point WireName="3:J2_j2" Position="265.845 268.519 0"/>
          <Point WireName="4:E3_e3" Position="584.275 351.33 0"/>
          <Point WireName="5:F3_j3" Position="413.453 346.286 0"/>
          <Point WireName="6:K3_k3" Position="198.915 335.356 0"/>
          <Point WireName="7:E4_e4" Position="579.026 417.316 0"/>
          <Point WireName="8:J4_f4" Position="345.929 409.445 0"/>
          <Point WireName="9:K4_k4" Position="192.399 405.587 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.02265"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.174515"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.60684"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-3.51038 -0.221625"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-11.6982 -2.16217"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-1.08891 -0.600847"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.44026 -3.36703"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="1.45334 -0.149355"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-0.731859 -0.809277"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-0.385226 -7.51489"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-12.1102 -4.67961"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-3.82568 -0.712225"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="444.386" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="444.386486"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="53" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="582.604 284.611 0"/>
          <Point WireName="2:I2_f2" Position="405.015 274.404 0"/>
          <Point WireName="3:J2_j2" Position="265.93 268.616 0"/>
          <Point WireName="4:E3_e3" Position="584.253 351.116 0"/>
          <Point WireName="5:F3_j3" Position="415.286 346.701 0"/>
          <Point WireName="6:K3_k3" Position="198.907 336.362 0"/>
          <Point WireName="7:E4_e4" Position="578.692 417.77 0"/>
          <Point WireName="8:J4_f4" Position="343.526 410.137 0"/>
          <Point WireName="9:K4_k4" Position="193.278 405.317 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.84504"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.147079"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.68474"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-4.26399 -0.4766"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-11.3802 -2.57524"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-1.58823 -1.28218"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="0.796176 -4.1456"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="0.618929 -0.532604"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-1.33083 -0.672784"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-1.35392 -7.66497"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-12.8897 -4.66153"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-3.54851 -1.89119"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="444.466" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="444.465871"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="54" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="582.761 284.508 0"/>
          <Point WireName="2:I2_f2" Position="403.669 274.497 0"/>
          <Point WireName="3:J2_j2" Position="265.442 269.074 0"/>
          <Point WireName="4:E3_e3" Position="584.651 351.327 0"/>
          <Point WireName="5:F3_j3" Position="415.959 346.857 0"/>
          <Point WireName="6:K3_k3" Position="198.114 337.387 0"/>
          <Point WireName="7:E4_e4" Position="578.72 417.681 0"/>
          <Point WireName="8:J4_f4" Position="341.675 410.488 0"/>
          <Point WireName="9:K4_k4" Position="192.645 404.673 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.74309"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.0851047"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.53332"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-3.75728 0.658104"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-10.8534 -1.39108"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-1.69216 0.00900382"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.50311 -2.73147"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-0.390402 0.520998"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-1.77181 1.07106"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-1.05711 -6.58524"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-12.2623 -3.32297"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-3.87075 -1.85016"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="444.544" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="444.543714"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="55" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="582.663 284.172 0"/>
          <Point WireName="2:I2_f2" Position="403.316 274.353 0"/>
          <Point WireName="3:J2_j2" Position="265.198 269.692 0"/>
          <Point WireName="4:E3_e3" Position="584.257 352.553 0"/>
          <Point WireName="5:F3_j3" Position="417.175 346.751 0"/>
          <Point WireName="6:K3_k3" Position="197.83 338.668 0"/>
          <Point WireName="7:E4_e4" Position="577.944 417.692 0"/>
          <Point WireName="8:J4_f4" Position="340.707 410.764 0"/>
          <Point WireName="9:K4_k4" Position="192.274 405.006 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.50238"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.182916"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.30194"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-4.95541 0.904145"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-10.8868 -1.15584"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-2.99502 0.715593"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-0.0465413 -0.955546"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-2.16918 0.623761"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-3.16316 2.30952"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-3.04374 -6.05678"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-12.373 -2.78791"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-5.40366 -1.59259"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="444.622" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="444.621843"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="56" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="582.894 284.976 0"/>
          <Point WireName="2:I2_f2" Position="402.939 274.977 0"/>
          <Point WireName="3:J2_j2" Position="265.67 270.491 0"/>
          <Point WireName="4:E3_e3" Position="584.404 354.054 0"/>
          <Point WireName="5:F3_j3" Position="418.472 347.517 0"/>
          <Point WireName="6:K3_k3" Position="198.835 339.349 0"/>
          <Point WireName="7:E4_e4" Position="578.063 418.545 0"/>
          <Point WireName="8:J4_f4" Position="340.855 411.428 0"/>
          <Point WireName="9:K4_k4" Position="192.749 405.673 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.53423"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.287431"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.21526"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.59957 1.6152"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-12.4736 -0.686592"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-4.38362 1.25461"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-1.79092 0.436922"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-3.62953 1.15607"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-4.0308 2.68159"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-4.83219 -5.32812"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-13.1657 -2.32523"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-6.81839 -1.25002"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="444.699" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="444.698929"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="57" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="583.936 285.466 0"/>
          <Point WireName="2:I2_f2" Position="403.938 275.387 0"/>
          <Point WireName="3:J2_j2" Position="266.055 271.678 0"/>
          <Point WireName="4:E3_e3" Position="585.095 354.77 0"/>
          <Point WireName="5:F3_j3" Position="419.89 348.184 0"/>
          <Point WireName="6:K3_k3" Position="199.813 339.962 0"/>
          <Point WireName="7:E4_e4" Position="579.26 418.954 0"/>
          <Point WireName="8:J4_f4" Position="340.68 412.303 0"/>
          <Point WireName="9:K4_k4" Position="193.156 406.998 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.3109"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.384705"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.15622"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.23712 3.22429"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-11.4539 0.806054"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-4.66728 3.43802"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-1.79222 2.25757"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-3.822 2.82328"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-3.733 4.25111"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-4.34055 -3.82905"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-13.0418 -0.404375"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-7.1043 1.01624"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="444.777" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="444.776971"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="58" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="584.509 286.752 0"/>
          <Point WireName="2:I2_f2" Position="400.604 276.823 0"/>
          <Point WireName="3:J2_j2" Position="265.716 273.234 0"/>
          <Point WireName="4:E3_e3" Position="585.838 356.099 0"/>
          <Point WireName="5:F3_j3" Position="421.495 349.6 0"/>
          <Point WireName="6:K3_k3" Position="199.884 340.069 0"/>
          <Point WireName="7:E4_e4" Position="579.596 420.443 0"/>
          <Point WireName="8:J4_f4" Position="338.864 413.378 0"/>
          <Point WireName="9:K4_k4" Position="192.856 407.991 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.68809"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.469083"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.1035"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-4.91751 4.21452"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-12.6922 1.88208"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-4.24386 4.47572"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-0.329464 3.26234"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-3.26642 3.72479"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-2.92348 3.76766"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-3.31222 -2.69214"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-12.2411 0.241068"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-6.69208 1.39082"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="444.856" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="444.855700"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="59" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="584.07 288.262 0"/>
          <Point WireName="2:I2_f2" Position="398.631 278.706 0"/>
          <Point WireName="3:J2_j2" Position="265.065 274.75 0"/>
          <Point WireName="4:E3_e3" Position="585.329 356.789 0"/>
          <Point WireName="5:F3_j3" Position="422.717 351.65 0"/>
          <Point WireName="6:K3_k3" Position="199.243 339.972 0"/>
          <Point WireName="7:E4_e4" Position="580.052 421.821 0"/>
          <Point WireName="8:J4_f4" Position="335.431 414.426 0"/>
          <Point WireName="9:K4_k4" Position="192.128 409.243 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.75547"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.62992"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.33495"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.08247 6.73056"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-14.3582 4.74816"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-5.60812 6.87623"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-1.57052 4.92738"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-4.14531 6.63077"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-4.28054 4.49995"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-3.59408 -0.369996"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-14.8968 2.20961"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-8.14206 3.44223"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="444.934" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="444.933586"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="60" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="582.972 289.128 0"/>
          <Point WireName="2:I2_f2" Position="396.636 279.946 0"/>
          <Point WireName="3:J2_j2" Position="264.27 276.248 0"/>
          <Point WireName="4:E3_e3" Position="585.092 357.307 0"/>
          <Point WireName="5:F3_j3" Position="424.667 353.101 0"/>
          <Point WireName="6:K3_k3" Position="198.035 340.077 0"/>
          <Point WireName="7:E4_e4" Position="580.29 423.386 0"/>
          <Point WireName="8:J4_f4" Position="331.857 415.076 0"/>
          <Point WireName="9:K4_k4" Position="190.966 410.28 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.75332"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.601348"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.52198"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.14091 7.25254"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-14.2554 5.69705"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-5.35718 8.04468"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-0.751711 5.08547"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-2.52535 7.66785"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-4.42456 4.26103"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-2.28329 0.817725"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-15.8998 2.55678"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-8.22346 4.11791"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="445.011" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="445.010914"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="61" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="581.897 289.568 0"/>
          <Point WireName="2:I2_f2" Position="393.273 280.712 0"/>
          <Point WireName="3:J2_j2" Position="264.156 276.641 0"/>
          <Point WireName="4:E3_e3" Position="584.412 357.863 0"/>
          <Point WireName="5:F3_j3" Position="425.911 353.936 0"/>
          <Point WireName="6:K3_k3" Position="197.207 340.854 0"/>
          <Point WireName="7:E4_e4" Position="578.848 424.718 0"/>
          <Point WireName="8:J4_f4" Position="329.396 415.342 0"/>
          <Point WireName="9:K4_k4" Position="191.122 410.939 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.07628"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.596818"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.58624"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-7.65833 6.5913"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-16.7995 5.39821"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-5.90073 7.30533"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-1.8602 4.52614"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-3.34028 7.3029"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-5.66602 3.88505"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-4.14026 1.02083"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-17.003 1.74497"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-8.4673 3.60941"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="445.089" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="445.089500"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="62" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="581.498 289.517 0"/>
          <Point WireName="2:I2_f2" Position="390.672 280.814 0"/>
          <Point WireName="3:J2_j2" Position="264.005 275.642 0"/>
          <Point WireName="4:E3_e3" Position="583.337 358.493 0"/>
          <Point WireName="5:F3_j3" Position="427.561 355.163 0"/>
          <Point WireName="6:K3_k3" Position="196.264 341.591 0"/>
          <Point WireName="7:E4_e4" Position="578.216 423.613 0"/>
          <Point WireName="8:J4_f4" Position="325.749 415.514 0"/>
          <Point WireName="9:K4_k4" Position="191.007 410.499 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.55807"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.681699"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="2.08049"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-7.83894 5.36768"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-19.2486 4.26377"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-5.80818 5.02681"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-2.70501 3.97041"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-1.34808 7.29618"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-6.34923 3.30909"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-4.53085 -1.28296"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-20.3995 0.639653"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-8.31156 1.84355"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="445.167" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="445.167243"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="63" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="580.617 289.004 0"/>
          <Point WireName="2:I2_f2" Position="389.067 280.608 0"/>
          <Point WireName="3:J2_j2" Position="264.105 275.119 0"/>
          <Point WireName="4:E3_e3" Position="582.197 358.794 0"/>
          <Point WireName="5:F3_j3" Position="428.456 355.391 0"/>
          <Point WireName="6:K3_k3" Position="196.517 341.826 0"/>
          <Point WireName="7:E4_e4" Position="577.867 422.578 0"/>
          <Point WireName="8:J4_f4" Position="323.67 415.603 0"/>
          <Point WireName="9:K4_k4" Position="192.161 410.117 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.59336"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.696652"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="2.22212"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-9.25116 4.2936"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-20.1569 3.45"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-6.20881 3.76778"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-4.37205 3.69272"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-2.53529 6.79365"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-6.58708 2.75542"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-5.4029 -2.91476"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-21.2319 0.0745627"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-7.64337 0.654938"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="445.246" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="445.246100"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="64" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="581.55 288.645 0"/>
          <Point WireName="2:I2_f2" Position="389.364 280.699 0"/>
          <Point WireName="3:J2_j2" Position="263.032 276.858 0"/>
          <Point WireName="4:E3_e3" Position="582.749 358.479 0"/>
          <Point WireName="5:F3_j3" Position="430.869 355.073 0"/>
          <Point WireName="6:K3_k3" Position="194.958 344.475 0"/>
          <Point WireName="7:E4_e4" Position="578.389 422.119 0"/>
          <Point WireName="8:J4_f4" Position="322.384 416.462 0"/>
          <Point WireName="9:K4_k4" Position="191.456 410.883 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.21093"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.694065"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="2.07345"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-8.58325 1.73642"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-18.5622 1.38866"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-7.53015 3.27661"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-4.06577 1.15481"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-2.38653 4.15177"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-8.37059 3.14261"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-5.10657 -5.62168"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-20.522 -1.24536"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-8.5539 -0.864593"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="445.323" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="445.323214"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="65" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="581.055 290.555 0"/>
          <Point WireName="2:I2_f2" Position="388.412 281.507 0"/>
          <Point WireName="3:J2_j2" Position="261.514 277.682 0"/>
          <Point WireName="4:E3_e3" Position="581.658 359.806 0"/>
          <Point WireName="5:F3_j3" Position="431.395 355.543 0"/>
          <Point WireName="6:K3_k3" Position="193.632 346.217 0"/>
          <Point WireName="7:E4_e4" Position="576.269 424.132 0"/>
          <Point WireName="8:J4_f4" Position="319.902 417.404 0"/>
          <Point WireName="9:K4_k4" Position="190.148 411.524 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.98486"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.754407"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.9934"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-8.6449 3.25043"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-18.027 1.90642"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-8.61553 3.81115"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-4.69499 2.06355"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-2.7926 4.19697"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-9.2366 4.59404"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-6.7366 -4.04801"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-21.0109 -0.599838"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-9.37379 -0.536657"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="445.401" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="445.401100"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="66" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="580.504 291.731 0"/>
          <Point WireName="2:I2_f2" Position="386.963 282.038 0"/>
          <Point WireName="3:J2_j2" Position="260.58 277.417 0"/>
          <Point WireName="4:E3_e3" Position="580.725 360.443 0"/>
          <Point WireName="5:F3_j3" Position="431.545 356.168 0"/>
          <Point WireName="6:K3_k3" Position="192.171 347.018 0"/>
          <Point WireName="7:E4_e4" Position="574.934 425.858 0"/>
          <Point WireName="8:J4_f4" Position="316.4 418.052 0"/>
          <Point WireName="9:K4_k4" Position="188.047 412.278 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.73117"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.679242"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.85165"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-8.96828 3.6595"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-17.1737 1.83371"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-9.3232 2.9107"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-5.36138 1.8959"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-5.10831 3.96347"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-10.4329 4.74927"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-7.7668 -3.16579"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-21.2768 -0.570181"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-11.1709 -0.466782"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="445.48" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="445.480029"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="67" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="579.157 292.93 0"/>
          <Point WireName="2:I2_f2" Position="384.321 282.791 0"/>
          <Point WireName="3:J2_j2" Position="259.755 278.229 0"/>
          <Point WireName="4:E3_e3" Position="580.082 360.761 0"/>
          <Point WireName="5:F3_j3" Position="432.842 357.742 0"/>
          <Point WireName="6:K3_k3" Position="191.272 348.24 0"/>
          <Point WireName="7:E4_e4" Position="573.465 426.445 0"/>
          <Point WireName="8:J4_f4" Position="312.608 418.773 0"/>
          <Point WireName="9:K4_k4" Position="187.693 414.205 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.6952"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.681063"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.91128"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-9.51833 4.41954"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-17.1916 2.19686"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-9.34399 3.23452"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-5.20342 1.73999"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-5.40426 4.93959"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-10.5223 5.43829"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-8.4316 -3.08693"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-21.6777 -0.286754"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-10.712 0.892093"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="445.557" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="445.557414"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="68" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="578.463 293.554 0"/>
          <Point WireName="2:I2_f2" Position="378.55 284.018 0"/>
          <Point WireName="3:J2_j2" Position="258.705 279.21 0"/>
          <Point WireName="4:E3_e3" Position="579.535 361.591 0"/>
          <Point WireName="5:F3_j3" Position="434.135 358.712 0"/>
          <Point WireName="6:K3_k3" Position="190.723 348.977 0"/>
          <Point WireName="7:E4_e4" Position="572.88 426.073 0"/>
          <Point WireName="8:J4_f4" Position="309.888 418.84 0"/>
          <Point WireName="9:K4_k4" Position="186.096 415.047 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.33994"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.71574"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.86226"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-10.1581 4.53038"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-21.4376 2.98071"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-10.3337 3.71703"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-5.67865 2.01765"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-5.97988 5.28144"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-10.9922 5.64029"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-8.92641 -4.05068"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-22.1816 -0.710506"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-12.212 1.15994"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="445.635" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="445.635329"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="69" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="578.268 293.579 0"/>
          <Point WireName="2:I2_f2" Position="375.369 285.35 0"/>
          <Point WireName="3:J2_j2" Position="257.189 281.145 0"/>
          <Point WireName="4:E3_e3" Position="579.083 362.155 0"/>
          <Point WireName="5:F3_j3" Position="434.796 358.755 0"/>
          <Point WireName="6:K3_k3" Position="190.44 349.772 0"/>
          <Point WireName="7:E4_e4" Position="572.742 425.963 0"/>
          <Point WireName="8:J4_f4" Position="307.139 419.346 0"/>
          <Point WireName="9:K4_k4" Position="185.589 415.441 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.53898"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.680458"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.95529"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-9.77856 4.30798"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-22.9516 4.03735"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-11.2607 5.2795"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-5.561 2.30544"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-6.16408 4.93273"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-10.6875 6.00979"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-8.49907 -4.46428"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-22.7792 -0.5394"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-12.1363 1.10021"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="445.714" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="445.714300"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="70" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="577.872 294.091 0"/>
          <Point WireName="2:I2_f2" Position="373.507 286.337 0"/>
          <Point WireName="3:J2_j2" Position="255.245 282.635 0"/>
          <Point WireName="4:E3_e3" Position="578.142 362.974 0"/>
          <Point WireName="5:F3_j3" Position="433.963 359.357 0"/>
          <Point WireName="6:K3_k3" Position="189.179 350.132 0"/>
          <Point WireName="7:E4_e4" Position="571.606 428.212 0"/>
          <Point WireName="8:J4_f4" Position="304.111 419.997 0"/>
          <Point WireName="9:K4_k4" Position="184.634 415.939 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.55366"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.767258"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="2.14255"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-10.2899 4.66146"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-24.3784 4.8537"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-13.3073 6.55307"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-6.61183 2.94889"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-7.81127 5.3027"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-12.0427 6.1236"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-9.73964 -2.40898"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-25.0846 -0.0939958"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-13.1797 1.33413"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="445.792" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="445.792329"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="71" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="578.253 295.209 0"/>
          <Point WireName="2:I2_f2" Position="371.786 287.339 0"/>
          <Point WireName="3:J2_j2" Position="254.737 283.495 0"/>
          <Point WireName="4:E3_e3" Position="577.266 363.729 0"/>
          <Point WireName="5:F3_j3" Position="434.283 360.472 0"/>
          <Point WireName="6:K3_k3" Position="187.702 350.764 0"/>
          <Point WireName="7:E4_e4" Position="570.311 430.495 0"/>
          <Point WireName="8:J4_f4" Position="301.564 421.248 0"/>
          <Point WireName="9:K4_k4" Position="183.96 417.141 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.68433"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.832701"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="2.22626"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-9.92115 4.41614"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-25.2501 4.54322"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-13.8185 6.0754"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-7.47833 2.31862"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-8.59721 4.99653"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-13.4991 5.40065"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-11.0023 -1.53448"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-26.3408 -0.178565"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-13.8109 1.15918"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="445.87" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="445.870100"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="72" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="576.911 296.121 0"/>
          <Point WireName="2:I2_f2" Position="371.417 287.654 0"/>
          <Point WireName="3:J2_j2" Position="254.96 283.695 0"/>
          <Point WireName="4:E3_e3" Position="576.235 364.369 0"/>
          <Point WireName="5:F3_j3" Position="435.169 361.057 0"/>
          <Point WireName="6:K3_k3" Position="187.168 351.602 0"/>
          <Point WireName="7:E4_e4" Position="569.077 431.915 0"/>
          <Point WireName="8:J4_f4" Position="300.606 421.628 0"/>
          <Point WireName="9:K4_k4" Position="183.604 418.134 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.27518"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.698841"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.86187"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-9.29102 2.82127"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-21.5463 2.47629"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-11.6065 3.82925"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-6.49208 0.405353"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-8.41309 2.94139"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-11.9971 3.75898"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-10.1745 -2.71255"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-22.2158 -2.22181"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-12.0859 -0.372935"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="445.948" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="445.947529"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="73" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="575.295 297.28 0"/>
          <Point WireName="2:I2_f2" Position="371.095 288.154 0"/>
          <Point WireName="3:J2_j2" Position="255.285 283.717 0"/>
          <Point WireName="4:E3_e3" Position="575.906 364.592 0"/>
          <Point WireName="5:F3_j3" Position="436.82 362.155 0"/>
          <Point WireName="6:K3_k3" Position="186.889 352.518 0"/>
          <Point WireName="7:E4_e4" Position="568.84 432.334 0"/>
          <Point WireName="8:J4_f4" Position="299.357 422.411 0"/>
          <Point WireName="9:K4_k4" Position="183.272 418.69 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.90217"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.720123"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.60623"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-10.4534 3.82751"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-19.4993 2.83102"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-10.7998 3.5808"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-6.35291 0.436836"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-8.73293 3.69445"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-11.7745 4.34283"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-9.9297 -2.5243"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-20.2249 -1.65018"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-11.9013 -0.188189"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="446.042" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="446.041643"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="74" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="575.557 297.663 0"/>
          <Point WireName="2:I2_f2" Position="370.322 288.413 0"/>
          <Point WireName="3:J2_j2" Position="255.535 283.913 0"/>
          <Point WireName="4:E3_e3" Position="576.152 364.323 0"/>
          <Point WireName="5:F3_j3" Position="438.906 362.23 0"/>
          <Point WireName="6:K3_k3" Position="186.612 353.029 0"/>
          <Point WireName="7:E4_e4" Position="569.542 432.304 0"/>
          <Point WireName="8:J4_f4" Position="297.373 423.09 0"/>
          <Point WireName="9:K4_k4" Position="182.86 418.572 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.90739"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.667752"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.64225"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-9.41829 5.26802"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-18.7277 4.20906"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-9.76978 4.88186"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-5.31085 1.20895"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-6.84372 4.78878"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-11.2473 5.95158"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-8.40953 -1.52932"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-20.2782 0.137851"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-11.4874 0.774588"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="446.132" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="446.132457"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="75" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="575.198 297.758 0"/>
          <Point WireName="2:I2_f2" Position="366.725 289.367 0"/>
          <Point WireName="3:J2_j2" Position="254.165 284.836 0"/>
          <Point WireName="4:E3_e3" Position="575.138 364.491 0"/>
          <Point WireName="5:F3_j3" Position="440.986 362.637 0"/>
          <Point WireName="6:K3_k3" Position="185.305 354.237 0"/>
          <Point WireName="7:E4_e4" Position="569.594 432.169 0"/>
          <Point WireName="8:J4_f4" Position="291.508 423.92 0"/>
          <Point WireName="9:K4_k4" Position="181.116 421.603 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.95233"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.601298"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.83515"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-8.60797 3.21991"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-18.8145 3.1963"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-9.9643 3.78919"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-5.10725 -0.813381"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-6.58778 2.93253"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-11.3284 5.12274"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-7.09104 -3.90114"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-21.5437 -1.02347"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-11.9578 1.72285"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="446.288" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="446.287704"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="76" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="573.824 298.371 0"/>
          <Point WireName="2:I2_f2" Position="364.971 289.338 0"/>
          <Point WireName="3:J2_j2" Position="253.331 284.575 0"/>
          <Point WireName="4:E3_e3" Position="574.915 365.884 0"/>
          <Point WireName="5:F3_j3" Position="443.07 363.642 0"/>
          <Point WireName="6:K3_k3" Position="184.725 353.903 0"/>
          <Point WireName="7:E4_e4" Position="568.323 433.018 0"/>
          <Point WireName="8:J4_f4" Position="288.406 423.691 0"/>
          <Point WireName="9:K4_k4" Position="180.287 421.698 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.81174"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.557224"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.84174"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-8.78954 3.47767"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-17.909 2.9856"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-9.60851 3.35213"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-4.09199 0.198633"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-5.17989 3.54758"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-10.6735 4.6215"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-7.07773 -3.46047"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-21.2857 -1.42436"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-11.5054 1.62436"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="446.378" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="446.377922"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="77" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="573.297 298.403 0"/>
          <Point WireName="2:I2_f2" Position="362.849 289.629 0"/>
          <Point WireName="3:J2_j2" Position="252.543 285.203 0"/>
          <Point WireName="4:E3_e3" Position="573.547 366.474 0"/>
          <Point WireName="5:F3_j3" Position="443.789 364.477 0"/>
          <Point WireName="6:K3_k3" Position="184.423 354.432 0"/>
          <Point WireName="7:E4_e4" Position="567.133 432.981 0"/>
          <Point WireName="8:J4_f4" Position="285.209 424.154 0"/>
          <Point WireName="9:K4_k4" Position="178.421 422.581 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.80276"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.563315"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.79009"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-8.31042 3.15768"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-17.6 2.99971"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-9.38759 3.65038"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-4.44071 0.410253"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-5.29441 3.93462"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-9.95251 4.79928"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-7.23403 -3.90133"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-21.4383 -1.26192"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-12.3349 2.12864"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="446.466" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="446.466476"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="78" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="573.161 298.797 0"/>
          <Point WireName="2:I2_f2" Position="361.808 289.714 0"/>
          <Point WireName="3:J2_j2" Position="252.071 285.646 0"/>
          <Point WireName="4:E3_e3" Position="572.84 366.593 0"/>
          <Point WireName="5:F3_j3" Position="444.33 364.755 0"/>
          <Point WireName="6:K3_k3" Position="183.844 354.391 0"/>
          <Point WireName="7:E4_e4" Position="566.893 432.911 0"/>
          <Point WireName="8:J4_f4" Position="283.739 424.108 0"/>
          <Point WireName="9:K4_k4" Position="177.021 423.093 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.63184"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.61135"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.61888"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-9.01668 1.27905"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-17.2745 0.769959"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-10.4119 1.62355"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-5.73586 -1.77944"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-7.82152 1.7198"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-11.0978 2.21329"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-8.08131 -6.31664"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-20.7758 -3.70193"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-14.3184 0.0603724"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="446.554" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="446.554157"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="79" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="572.177 299.59 0"/>
          <Point WireName="2:I2_f2" Position="361.611 289.838 0"/>
          <Point WireName="3:J2_j2" Position="251.972 286.334 0"/>
          <Point WireName="4:E3_e3" Position="571.784 366.699 0"/>
          <Point WireName="5:F3_j3" Position="445.179 364.807 0"/>
          <Point WireName="6:K3_k3" Position="183.743 354.338 0"/>
          <Point WireName="7:E4_e4" Position="566.66 432.466 0"/>
          <Point WireName="8:J4_f4" Position="282.933 424.179 0"/>
          <Point WireName="9:K4_k4" Position="177.214 422.973 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.28487"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.625132"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.40111"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-9.15232 1.69499"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-14.8746 0.49414"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-9.64963 1.78448"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-5.95429 -2.10109"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-8.4153 1.18826"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-10.3468 1.55165"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-7.48745 -7.2404"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-18.2259 -4.1321"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-13.2849 -0.719072"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="446.64" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="446.639904"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="80" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="571.231 300.019 0"/>
          <Point WireName="2:I2_f2" Position="360.045 290.143 0"/>
          <Point WireName="3:J2_j2" Position="251.75 286.327 0"/>
          <Point WireName="4:E3_e3" Position="571.95 366.954 0"/>
          <Point WireName="5:F3_j3" Position="446.016 364.954 0"/>
          <Point WireName="6:K3_k3" Position="183.126 353.988 0"/>
          <Point WireName="7:E4_e4" Position="566.448 432.439 0"/>
          <Point WireName="8:J4_f4" Position="282.29 423.87 0"/>
          <Point WireName="9:K4_k4" Position="176.779 422.383 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.9797"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.92414"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.02811"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-9.73761 2.75601"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-13.0244 1.65911"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-9.51848 2.56371"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-5.38896 -1.26514"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-11.1761 1.80771"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-10.5743 1.96892"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-7.26272 -6.73675"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-14.1617 -3.59865"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-13.2919 -0.5933"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="446.806" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="446.806357"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="81" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="571.266 299.763 0"/>
          <Point WireName="2:I2_f2" Position="359.313 290.132 0"/>
          <Point WireName="3:J2_j2" Position="252.196 286.124 0"/>
          <Point WireName="4:E3_e3" Position="571.976 366.611 0"/>
          <Point WireName="5:F3_j3" Position="446.184 364.696 0"/>
          <Point WireName="6:K3_k3" Position="183.173 354.07 0"/>
          <Point WireName="7:E4_e4" Position="566.36 432.218 0"/>
          <Point WireName="8:J4_f4" Position="282.242 423.476 0"/>
          <Point WireName="9:K4_k4" Position="177.478 422.204 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.03267"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.99783"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.00103"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-9.82932 2.36658"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-13.3063 1.55982"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-9.20124 2.25986"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-5.48213 -1.74892"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-11.8758 1.39064"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-10.6474 1.94878"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-7.46154 -7.10463"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-13.5237 -4.07755"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-12.706 -0.880653"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="446.89" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="446.889860"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="82" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="571.507 299.638 0"/>
          <Point WireName="2:I2_f2" Position="358.151 290.035 0"/>
          <Point WireName="3:J2_j2" Position="251.99 285.817 0"/>
          <Point WireName="4:E3_e3" Position="572.398 366.5 0"/>
          <Point WireName="5:F3_j3" Position="447.04 364.905 0"/>
          <Point WireName="6:K3_k3" Position="181.805 354.292 0"/>
          <Point WireName="7:E4_e4" Position="567.509 431.828 0"/>
          <Point WireName="8:J4_f4" Position="281.596 422.986 0"/>
          <Point WireName="9:K4_k4" Position="177.708 421.652 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.20291"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.882339"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.06051"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-9.57163 2.23665"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-14.4531 1.46234"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-9.39009 1.9553"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-5.04225 -1.86467"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-11.0007 1.59712"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-11.9967 2.17398"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-6.29277 -7.50053"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-14.147 -4.56709"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-12.4548 -1.4298"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="446.973" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="446.973190"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="83" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="571.552 299.657 0"/>
          <Point WireName="2:I2_f2" Position="359.251 290.108 0"/>
          <Point WireName="3:J2_j2" Position="253.268 285.908 0"/>
          <Point WireName="4:E3_e3" Position="573.187 366.565 0"/>
          <Point WireName="5:F3_j3" Position="449.599 365.358 0"/>
          <Point WireName="6:K3_k3" Position="183.335 354.655 0"/>
          <Point WireName="7:E4_e4" Position="567.299 431.808 0"/>
          <Point WireName="8:J4_f4" Position="280.698 423.329 0"/>
          <Point WireName="9:K4_k4" Position="179.58 423.468 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.12537"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.66458"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.19254"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-9.52918 2.24913"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-13.3433 1.52648"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-8.11429 2.03516"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-4.25663 -1.80799"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-8.46098 2.03899"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-10.4695 2.52368"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-6.50574 -7.53066"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-15.0277 -4.23661"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-10.5857 0.372018"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="447.055" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="447.054862"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="84" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="573.268 298.906 0"/>
          <Point WireName="2:I2_f2" Position="358.85 289.83 0"/>
          <Point WireName="3:J2_j2" Position="253.752 285.615 0"/>
          <Point WireName="4:E3_e3" Position="574.051 366.01 0"/>
          <Point WireName="5:F3_j3" Position="451.547 365.594 0"/>
          <Point WireName="6:K3_k3" Position="183.804 354.562 0"/>
          <Point WireName="7:E4_e4" Position="567.806 431.076 0"/>
          <Point WireName="8:J4_f4" Position="279.54 423.289 0"/>
          <Point WireName="9:K4_k4" Position="179.671 424.458 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.31585"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.51438"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.34068"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-7.78901 1.49372"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-13.7098 1.25674"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-7.60672 1.75599"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-3.36301 -2.36882"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-6.50023 2.27616"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-9.97276 2.44811"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-5.96595 -8.26921"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-16.1359 -4.26572"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-10.4633 1.37695"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="447.136" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="447.135609"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="85" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="573.729 298.792 0"/>
          <Point WireName="2:I2_f2" Position="357.37 289.676 0"/>
          <Point WireName="3:J2_j2" Position="253.615 285.842 0"/>
          <Point WireName="4:E3_e3" Position="573.108 365.821 0"/>
          <Point WireName="5:F3_j3" Position="453.105 364.97 0"/>
          <Point WireName="6:K3_k3" Position="183.891 354.505 0"/>
          <Point WireName="7:E4_e4" Position="567.615 430.984 0"/>
          <Point WireName="8:J4_f4" Position="278.181 423.361 0"/>
          <Point WireName="9:K4_k4" Position="178.884 424.016 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.45599"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.374476"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.32663"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.05521 -0.197642"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-13.1516 -0.427261"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-6.47171 0.428019"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-3.02836 -4.14229"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-4.65559 0.0331118"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-8.60932 0.833146"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-4.87328 -9.95342"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-15.1584 -5.72167"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-9.96791 -0.62987"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="447.215" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="447.214863"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="86" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="573.734 298.985 0"/>
          <Point WireName="2:I2_f2" Position="355.126 289.052 0"/>
          <Point WireName="3:J2_j2" Position="254.28 285.118 0"/>
          <Point WireName="4:E3_e3" Position="572.835 365.469 0"/>
          <Point WireName="5:F3_j3" Position="453.605 364.706 0"/>
          <Point WireName="6:K3_k3" Position="184.269 353.723 0"/>
          <Point WireName="7:E4_e4" Position="567 430.912 0"/>
          <Point WireName="8:J4_f4" Position="275.205 423.25 0"/>
          <Point WireName="9:K4_k4" Position="179.632 422.853 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.69711"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.343503"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.455"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-4.85652 -0.197482"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-12.7712 -1.25557"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-4.59458 -0.597876"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-2.10415 -4.72475"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-4.77792 -0.577819"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-7.01163 -0.31069"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-4.28831 -10.2925"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-14.8596 -6.10949"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-7.99758 -2.1922"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="447.294" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="447.293965"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="87" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="573.689 299.028 0"/>
          <Point WireName="2:I2_f2" Position="354.779 288.711 0"/>
          <Point WireName="3:J2_j2" Position="254.85 284.64 0"/>
          <Point WireName="4:E3_e3" Position="572.576 365.815 0"/>
          <Point WireName="5:F3_j3" Position="455.241 364.507 0"/>
          <Point WireName="6:K3_k3" Position="184.957 353.017 0"/>
          <Point WireName="7:E4_e4" Position="567.21 431.016 0"/>
          <Point WireName="8:J4_f4" Position="274.042 422.995 0"/>
          <Point WireName="9:K4_k4" Position="180.093 422.05 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.68498"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.457003"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.51231"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.92647 1.03837"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-14.2927 -0.578466"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-6.00858 -0.198332"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-4.40893 -3.21695"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-6.18393 0.228751"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-8.31974 -0.232337"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-6.14437 -9.05726"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-16.7852 -5.45794"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-9.55288 -2.24125"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="447.374" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="447.373546"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="88" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="573.888 298.48 0"/>
          <Point WireName="2:I2_f2" Position="354.226 288.866 0"/>
          <Point WireName="3:J2_j2" Position="254.691 284.947 0"/>
          <Point WireName="4:E3_e3" Position="572.811 365.145 0"/>
          <Point WireName="5:F3_j3" Position="455.375 364.261 0"/>
          <Point WireName="6:K3_k3" Position="184.995 353.418 0"/>
          <Point WireName="7:E4_e4" Position="567.365 430.464 0"/>
          <Point WireName="8:J4_f4" Position="272.592 423.559 0"/>
          <Point WireName="9:K4_k4" Position="180.932 422.294 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.36568"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.675818"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.35966"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.32493 0.0745485"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-12.2443 -1.0639"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-5.71489 -0.777584"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-3.819 -4.34371"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-8.40194 -0.752955"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-7.86714 -0.853497"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-5.6816 -10.1082"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-14.7825 -5.68587"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-8.34772 -3.061"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="447.45" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="447.449959"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="89" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="574.541 298.253 0"/>
          <Point WireName="2:I2_f2" Position="353.602 289.514 0"/>
          <Point WireName="3:J2_j2" Position="253.583 285.711 0"/>
          <Point WireName="4:E3_e3" Position="573.698 365.394 0"/>
          <Point WireName="5:F3_j3" Position="456.346 364.418 0"/>
          <Point WireName="6:K3_k3" Position="183.763 353.999 0"/>
          <Point WireName="7:E4_e4" Position="568.42 430.747 0"/>
          <Point WireName="8:J4_f4" Position="270.365 424.63 0"/>
          <Point WireName="9:K4_k4" Position="180.634 423.629 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.19622"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.770977"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.43584"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.16113 -0.513358"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-12.2496 -0.923026"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-7.28125 -0.65535"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-3.44468 -4.49151"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-9.30371 -1.14442"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-9.57407 -1.00593"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-5.16292 -10.2573"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-15.9003 -5.23427"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-9.14353 -2.49501"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="447.526" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="447.526334"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="90" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="574.824 298.24 0"/>
          <Point WireName="2:I2_f2" Position="352.746 290.043 0"/>
          <Point WireName="3:J2_j2" Position="253.771 286.201 0"/>
          <Point WireName="4:E3_e3" Position="573.578 366.181 0"/>
          <Point WireName="5:F3_j3" Position="457.71 364.896 0"/>
          <Point WireName="6:K3_k3" Position="184.178 354.313 0"/>
          <Point WireName="7:E4_e4" Position="568.323 431.474 0"/>
          <Point WireName="8:J4_f4" Position="270.019 425.042 0"/>
          <Point WireName="9:K4_k4" Position="181.67 424.95 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.20518"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.798676"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.38413"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.39267 -0.759971"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-12.5716 -0.735288"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-7.59288 -0.618851"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-4.11013 -3.96035"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-9.81145 -1.05044"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-9.68683 -1.21319"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-5.83645 -9.8104"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-15.3298 -5.2447"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-8.66631 -1.71881"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="447.603" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="447.602540"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="91" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="575.479 297.945 0"/>
          <Point WireName="2:I2_f2" Position="351.056 290.937 0"/>
          <Point WireName="3:J2_j2" Position="253.979 287.481 0"/>
          <Point WireName="4:E3_e3" Position="573.655 366.66 0"/>
          <Point WireName="5:F3_j3" Position="458.608 365.52 0"/>
          <Point WireName="6:K3_k3" Position="184.961 355.053 0"/>
          <Point WireName="7:E4_e4" Position="567.463 432.412 0"/>
          <Point WireName="8:J4_f4" Position="268.545 425.596 0"/>
          <Point WireName="9:K4_k4" Position="181.152 427.219 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.29555"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.922439"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.22708"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-5.07967 0.240382"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-12.443 1.45048"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-6.73069 1.8853"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-3.3906 -2.21377"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-9.80552 0.759352"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-8.26597 0.710487"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-6.0692 -7.63109"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-14.5477 -3.45078"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-8.56173 1.70753"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="447.676" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="447.676390"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="92" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="574.844 297.76 0"/>
          <Point WireName="2:I2_f2" Position="348.335 292.151 0"/>
          <Point WireName="3:J2_j2" Position="253.365 289.059 0"/>
          <Point WireName="4:E3_e3" Position="574.225 367.068 0"/>
          <Point WireName="5:F3_j3" Position="460.088 366.524 0"/>
          <Point WireName="6:K3_k3" Position="184.497 356.93 0"/>
          <Point WireName="7:E4_e4" Position="567.431 433.248 0"/>
          <Point WireName="8:J4_f4" Position="264.596 427.15 0"/>
          <Point WireName="9:K4_k4" Position="179.17 427.434 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.48352"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.917416"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.33542"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-4.74465 -0.0127756"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-13.2091 2.5357"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-6.3713 3.25327"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-1.87446 -1.89638"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-8.65756 1.5764"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-7.77852 2.32606"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-5.17907 -6.90688"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-16.1848 -2.08671"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-9.61621 1.63905"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="447.75" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="447.749698"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="93" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="574.275 299.865 0"/>
          <Point WireName="2:I2_f2" Position="347.383 292.583 0"/>
          <Point WireName="3:J2_j2" Position="253.214 289.426 0"/>
          <Point WireName="4:E3_e3" Position="573.987 368.071 0"/>
          <Point WireName="5:F3_j3" Position="462.018 367.788 0"/>
          <Point WireName="6:K3_k3" Position="184.486 357.727 0"/>
          <Point WireName="7:E4_e4" Position="567.447 434.149 0"/>
          <Point WireName="8:J4_f4" Position="262.236 427.948 0"/>
          <Point WireName="9:K4_k4" Position="177.493 428.586 0"/>
        </SegmentedPoints>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.6701"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.764582"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.5609"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.9728 3.49429"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-15.991 4.31337"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-8.17565 4.94804"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-3.7827 0.498957"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-8.18377 4.21552"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-9.45432 4.42652"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-6.844 -4.62369"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-20.4232 0.0186761"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-12.9692 4.08454"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="447.829" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="447.829025"/>
        </TrackedFrame>
      </Frame>
    </ValidationData>
    <CalibrationData>
      <Frame Index="0" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="583.436 238.673 0"/>
          <Point WireName="2:I2_f2" Position="392.564 226.287 0"/>
          <Point WireName="3:J2_j2" Position="268.977 221.635 0"/>
          <Point WireName="4:E3_e3" Position="584.643 304.899 0"/>
          <Point WireName="5:F3_j3" Position="440.447 300.829 0"/>
          <Point WireName="6:K3_k3" Position="203.679 285.875 0"/>
          <Point WireName="7:E4_e4" Position="580.587 371.468 0"/>
          <Point WireName="8:J4_f4" Position="330.837 361.24 0"/>
          <Point WireName="9:K4_k4" Position="197.743 355.797 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="392.564 226.287 0 1" PositionInProbeFrame="28.394 15.644 -1.29347 1"/>
          <MiddleWire PositionInImageFrame="440.447 300.829 0 1" PositionInProbeFrame="33.5901 12.0809 -1.54736 1"/>
          <MiddleWire PositionInImageFrame="330.837 361.24 0 1" PositionInProbeFrame="38.2863 20.6318 -0.631613 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.643591"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.10141"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.764716"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-9.67951 4.2159"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-7.98269 0.453111"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-3.9222 1.51704"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-6.91794 0.521876"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-12.1777 2.67309"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-3.62168 -1.29536"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-9.41804 -2.82966"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-10.2513 -1.91146"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-8.00281 -1.29451"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="425.399" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="425.398686"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="1" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="582.967 241.44 0"/>
          <Point WireName="2:I2_f2" Position="391.735 228.37 0"/>
          <Point WireName="3:J2_j2" Position="268.893 222.831 0"/>
          <Point WireName="4:E3_e3" Position="584.265 306.971 0"/>
          <Point WireName="5:F3_j3" Position="440.485 302.731 0"/>
          <Point WireName="6:K3_k3" Position="203.325 286.737 0"/>
          <Point WireName="7:E4_e4" Position="579.399 373.859 0"/>
          <Point WireName="8:J4_f4" Position="330.484 362.777 0"/>
          <Point WireName="9:K4_k4" Position="198.039 356.542 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="391.735 228.37 0 1" PositionInProbeFrame="28.3949 15.7981 -1.22708 1"/>
          <MiddleWire PositionInImageFrame="440.485 302.731 0 1" PositionInProbeFrame="33.5903 12.1541 -1.53433 1"/>
          <MiddleWire PositionInImageFrame="330.484 362.777 0 1" PositionInProbeFrame="38.2765 20.7473 -0.67059 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.643847"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.12345"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.647987"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-8.80543 6.96415"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-7.27479 2.585"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-2.67195 2.79197"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-5.93021 2.57293"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-11.0636 4.58334"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-2.62237 -0.337466"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-9.21917 -0.462002"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-8.94479 -0.30948"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-6.33167 -0.455466"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="425.478" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="425.477657"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="2" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="582.268 241.604 0"/>
          <Point WireName="2:I2_f2" Position="392.325 228.848 0"/>
          <Point WireName="3:J2_j2" Position="267.656 224.209 0"/>
          <Point WireName="4:E3_e3" Position="583.528 307.628 0"/>
          <Point WireName="5:F3_j3" Position="438.03 303.351 0"/>
          <Point WireName="6:K3_k3" Position="201.588 288.938 0"/>
          <Point WireName="7:E4_e4" Position="578.694 374.501 0"/>
          <Point WireName="8:J4_f4" Position="330.026 363.958 0"/>
          <Point WireName="9:K4_k4" Position="195.617 357.999 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="392.325 228.848 0 1" PositionInProbeFrame="28.2619 15.6341 -1.58563 1"/>
          <MiddleWire PositionInImageFrame="438.03 303.351 0 1" PositionInProbeFrame="33.4582 12.2307 -1.78149 1"/>
          <MiddleWire PositionInImageFrame="330.026 363.958 0 1" PositionInProbeFrame="38.1546 20.6118 -0.91195 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.591485"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.43083"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.750824"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-9.71715 8.4635"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-6.82094 4.45908"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-4.13527 5.60015"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-6.85816 4.56102"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-13.8322 6.57154"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-4.56441 3.31011"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-10.0915 1.50807"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-9.44445 2.2809"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-8.93553 2.44511"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="425.556" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="425.555686"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="3" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="582.651 244.404 0"/>
          <Point WireName="2:I2_f2" Position="391.497 232.484 0"/>
          <Point WireName="3:J2_j2" Position="267.222 227.509 0"/>
          <Point WireName="4:E3_e3" Position="582.43 311.067 0"/>
          <Point WireName="5:F3_j3" Position="437.837 306.885 0"/>
          <Point WireName="6:K3_k3" Position="201.619 291.484 0"/>
          <Point WireName="7:E4_e4" Position="578.246 378.469 0"/>
          <Point WireName="8:J4_f4" Position="329.006 367.476 0"/>
          <Point WireName="9:K4_k4" Position="195.587 360.884 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="391.497 232.484 0 1" PositionInProbeFrame="28.3693 15.8453 -1.37933 1"/>
          <MiddleWire PositionInImageFrame="437.837 306.885 0 1" PositionInProbeFrame="33.5647 12.3477 -1.63477 1"/>
          <MiddleWire PositionInImageFrame="329.006 367.476 0 1" PositionInProbeFrame="38.2585 20.837 -0.723667 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.660764"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.38231"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.708522"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-7.47638 9.97526"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-6.13588 6.84487"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-2.72889 7.69975"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-6.07211 6.70995"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-11.6625 8.87585"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-2.67182 4.67113"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-8.63159 4.18517"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-8.98589 4.55632"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-7.0787 4.14354"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="425.634" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="425.633871"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="4" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="583.202 246.287 0"/>
          <Point WireName="2:I2_f2" Position="392.762 233.905 0"/>
          <Point WireName="3:J2_j2" Position="267.902 228.957 0"/>
          <Point WireName="4:E3_e3" Position="582.297 313.317 0"/>
          <Point WireName="5:F3_j3" Position="437.714 308.038 0"/>
          <Point WireName="6:K3_k3" Position="202.388 292.583 0"/>
          <Point WireName="7:E4_e4" Position="578.312 380.377 0"/>
          <Point WireName="8:J4_f4" Position="330.492 368.882 0"/>
          <Point WireName="9:K4_k4" Position="196.076 362.183 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="392.762 233.905 0 1" PositionInProbeFrame="28.3813 15.6908 -1.49538 1"/>
          <MiddleWire PositionInImageFrame="437.714 308.038 0 1" PositionInProbeFrame="33.5829 12.2761 -1.67614 1"/>
          <MiddleWire PositionInImageFrame="330.492 368.882 0 1" PositionInProbeFrame="38.2644 20.6464 -0.886863 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.711837"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.48702"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.785312"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-8.20145 11.4452"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-6.14593 7.96888"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-3.34238 8.92776"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-7.43761 8.55131"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-13.0259 9.70271"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-3.15593 5.59143"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-9.75318 5.68683"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-8.6844 5.70689"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-7.7983 5.26723"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="425.712" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="425.712014"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="5" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="583.241 246.631 0"/>
          <Point WireName="2:I2_f2" Position="392.388 233.543 0"/>
          <Point WireName="3:J2_j2" Position="268.531 228.721 0"/>
          <Point WireName="4:E3_e3" Position="583.158 313.409 0"/>
          <Point WireName="5:F3_j3" Position="438.796 308.118 0"/>
          <Point WireName="6:K3_k3" Position="202.873 292.927 0"/>
          <Point WireName="7:E4_e4" Position="579.298 380.117 0"/>
          <Point WireName="8:J4_f4" Position="330.799 368.543 0"/>
          <Point WireName="9:K4_k4" Position="196.576 362.282 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="392.388 233.543 0 1" PositionInProbeFrame="28.3967 15.7953 -1.25174 1"/>
          <MiddleWire PositionInImageFrame="438.796 308.118 0 1" PositionInProbeFrame="33.5937 12.2874 -1.53923 1"/>
          <MiddleWire PositionInImageFrame="330.799 368.543 0 1" PositionInProbeFrame="38.2665 20.7189 -0.751878 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.746658"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.35986"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.711666"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-7.77774 11.7635"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-6.53638 7.69906"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-2.34063 8.89253"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-6.14657 8.61826"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-10.9542 9.88301"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-2.25481 6.18275"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-8.29134 5.40315"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-8.42683 5.49519"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-6.83661 5.61387"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="425.79" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="425.789829"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="6" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="583.995 246.91 0"/>
          <Point WireName="2:I2_f2" Position="393.267 234.021 0"/>
          <Point WireName="3:J2_j2" Position="269.321 229.086 0"/>
          <Point WireName="4:E3_e3" Position="583.23 314.181 0"/>
          <Point WireName="5:F3_j3" Position="438.2 308.448 0"/>
          <Point WireName="6:K3_k3" Position="203.704 292.826 0"/>
          <Point WireName="7:E4_e4" Position="579.16 381.006 0"/>
          <Point WireName="8:J4_f4" Position="331.535 368.948 0"/>
          <Point WireName="9:K4_k4" Position="197.093 362.409 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="393.267 234.021 0 1" PositionInProbeFrame="28.479 15.8593 -1.47133 1"/>
          <MiddleWire PositionInImageFrame="438.2 308.448 0 1" PositionInProbeFrame="33.6587 12.4321 -1.88953 1"/>
          <MiddleWire PositionInImageFrame="331.535 368.948 0 1" PositionInProbeFrame="38.3426 20.76 -1.02026 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.54418"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.58234"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.588551"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-5.98887 10.4285"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-3.68071 6.7316"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-0.524303 7.84838"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-5.00128 7.77273"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-11.8401 8.62029"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-0.360646 4.71039"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-7.31814 4.67112"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-5.3167 4.49957"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-5.2187 4.36696"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="425.87" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="425.869557"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="7" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="584.163 247.135 0"/>
          <Point WireName="2:I2_f2" Position="393.295 235.083 0"/>
          <Point WireName="3:J2_j2" Position="268.63 230.18 0"/>
          <Point WireName="4:E3_e3" Position="583.077 314.366 0"/>
          <Point WireName="5:F3_j3" Position="438.048 309.216 0"/>
          <Point WireName="6:K3_k3" Position="203.645 293.719 0"/>
          <Point WireName="7:E4_e4" Position="579.288 381.015 0"/>
          <Point WireName="8:J4_f4" Position="332.128 369.953 0"/>
          <Point WireName="9:K4_k4" Position="197.047 362.931 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="393.295 235.083 0 1" PositionInProbeFrame="28.6829 15.8633 -1.42406 1"/>
          <MiddleWire PositionInImageFrame="438.048 309.216 0 1" PositionInProbeFrame="33.875 12.4823 -1.76005 1"/>
          <MiddleWire PositionInImageFrame="332.128 369.953 0 1" PositionInProbeFrame="38.5385 20.764 -0.98453 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.457973"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.39247"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.48483"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-5.45278 7.59645"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-3.81341 5.02294"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-0.882764 6.40128"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-4.67637 4.90847"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-10.7821 6.59783"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="0.0155776 3.17372"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-6.60187 1.63808"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-4.83458 2.83157"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-4.71989 2.46611"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="425.947" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="425.947457"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="8" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="584.627 247.001 0"/>
          <Point WireName="2:I2_f2" Position="392.819 235.19 0"/>
          <Point WireName="3:J2_j2" Position="267.772 230.493 0"/>
          <Point WireName="4:E3_e3" Position="583.414 314.373 0"/>
          <Point WireName="5:F3_j3" Position="438.024 308.998 0"/>
          <Point WireName="6:K3_k3" Position="202.705 294.906 0"/>
          <Point WireName="7:E4_e4" Position="579.686 380.948 0"/>
          <Point WireName="8:J4_f4" Position="332.563 370.109 0"/>
          <Point WireName="9:K4_k4" Position="196.783 363.292 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="392.819 235.19 0 1" PositionInProbeFrame="28.785 15.9307 -1.3117 1"/>
          <MiddleWire PositionInImageFrame="438.024 308.998 0 1" PositionInProbeFrame="33.98 12.5349 -1.65178 1"/>
          <MiddleWire PositionInImageFrame="332.563 370.109 0 1" PositionInProbeFrame="38.6276 20.789 -0.972985 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.459695"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.23208"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.401766"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-4.3553 6.06425"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-4.05049 3.84564"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-1.15759 5.53722"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-3.63293 3.52907"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-9.53285 5.12009"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-0.278864 3.24043"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-5.42478 0.197668"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-4.13576 1.76302"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-4.26489 1.71939"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="426.025" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="426.025257"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="9" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="584.371 247.339 0"/>
          <Point WireName="2:I2_f2" Position="392.351 235.762 0"/>
          <Point WireName="3:J2_j2" Position="265.396 229.812 0"/>
          <Point WireName="4:E3_e3" Position="583.093 314.867 0"/>
          <Point WireName="5:F3_j3" Position="434.079 309.474 0"/>
          <Point WireName="6:K3_k3" Position="200.386 296.877 0"/>
          <Point WireName="7:E4_e4" Position="578.996 381.316 0"/>
          <Point WireName="8:J4_f4" Position="333.997 369.95 0"/>
          <Point WireName="9:K4_k4" Position="194.744 364.699 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="392.351 235.762 0 1" PositionInProbeFrame="29.0568 15.7454 -1.47117 1"/>
          <MiddleWire PositionInImageFrame="434.079 309.474 0 1" PositionInProbeFrame="34.2113 12.6557 -2.04323 1"/>
          <MiddleWire PositionInImageFrame="333.997 369.95 0 1" PositionInProbeFrame="38.8785 20.4611 -1.35818 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.438592"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.54967"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.761925"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-5.85539 2.24139"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-5.87265 0.469659"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-4.80869 1.05643"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-5.11955 -0.141133"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-14.5251 1.59457"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-3.80137 1.47876"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-7.20317 -3.60421"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-3.88884 -2.28962"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-7.42893 -0.611335"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="426.104" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="426.104243"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="10" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="582.18 248.989 0"/>
          <Point WireName="2:I2_f2" Position="392.652 237.224 0"/>
          <Point WireName="3:J2_j2" Position="264.895 230.308 0"/>
          <Point WireName="4:E3_e3" Position="581.813 316.385 0"/>
          <Point WireName="5:F3_j3" Position="431.292 311.142 0"/>
          <Point WireName="6:K3_k3" Position="199.562 297.805 0"/>
          <Point WireName="7:E4_e4" Position="576.782 382.94 0"/>
          <Point WireName="8:J4_f4" Position="334.522 370.957 0"/>
          <Point WireName="9:K4_k4" Position="194.501 364.954 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="392.652 237.224 0 1" PositionInProbeFrame="28.9994 15.6179 -1.79628 1"/>
          <MiddleWire PositionInImageFrame="431.292 311.142 0 1" PositionInProbeFrame="34.143 12.7777 -2.32998 1"/>
          <MiddleWire PositionInImageFrame="334.522 370.957 0 1" PositionInProbeFrame="38.8311 20.3371 -1.61186 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.553669"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.87963"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.995936"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-7.92924 4.3127"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-5.39264 2.32156"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-5.19828 1.91646"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-6.29079 1.78416"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-17.3164 3.63984"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-4.5227 2.74584"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-9.31713 -1.58447"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-3.12355 -0.92565"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-7.57942 -0.0301083"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="426.182" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="426.181986"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="11" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="581.325 248.627 0"/>
          <Point WireName="2:I2_f2" Position="391.655 237.084 0"/>
          <Point WireName="3:J2_j2" Position="264.713 230.445 0"/>
          <Point WireName="4:E3_e3" Position="581.371 316.262 0"/>
          <Point WireName="5:F3_j3" Position="428.487 310.927 0"/>
          <Point WireName="6:K3_k3" Position="198.735 298.51 0"/>
          <Point WireName="7:E4_e4" Position="576.172 382.605 0"/>
          <Point WireName="8:J4_f4" Position="334.659 370.821 0"/>
          <Point WireName="9:K4_k4" Position="194.613 365.746 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="391.655 237.084 0 1" PositionInProbeFrame="29.0924 15.6847 -1.57953 1"/>
          <MiddleWire PositionInImageFrame="428.487 310.927 0 1" PositionInProbeFrame="34.1744 12.9479 -2.58184 1"/>
          <MiddleWire PositionInImageFrame="334.659 370.821 0 1" PositionInProbeFrame="38.9127 20.3277 -1.55659 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.523547"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.08985"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.960283"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-8.65656 3.03754"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-6.71927 1.16528"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-5.25863 1.00783"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-6.62661 0.734399"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-19.385 2.4723"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-5.25096 2.36507"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-9.84086 -2.86011"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-3.44186 -2.13095"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-7.38776 -0.336736"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="426.26" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="426.259871"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="12" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="580.517 249.418 0"/>
          <Point WireName="2:I2_f2" Position="391.07 237.504 0"/>
          <Point WireName="3:J2_j2" Position="263.703 230.761 0"/>
          <Point WireName="4:E3_e3" Position="580.684 317.252 0"/>
          <Point WireName="5:F3_j3" Position="427.397 311.246 0"/>
          <Point WireName="6:K3_k3" Position="197.078 298.818 0"/>
          <Point WireName="7:E4_e4" Position="575.695 383.324 0"/>
          <Point WireName="8:J4_f4" Position="334.189 371.263 0"/>
          <Point WireName="9:K4_k4" Position="193.636 366.03 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="391.07 237.504 0 1" PositionInProbeFrame="29.0646 15.7021 -1.64825 1"/>
          <MiddleWire PositionInImageFrame="427.397 311.246 0 1" PositionInProbeFrame="34.1523 12.9975 -2.585 1"/>
          <MiddleWire PositionInImageFrame="334.189 371.263 0 1" PositionInProbeFrame="38.8866 20.3483 -1.6092 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.557473"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.10682"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.00558"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-8.83872 4.11537"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-6.72679 1.87769"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-5.65676 1.62293"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-6.6759 2.00946"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-19.7755 3.08506"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-6.28606 2.97246"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-9.66927 -1.85887"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-3.30156 -1.3986"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-7.73289 0.243932"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="426.34" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="426.339843"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="13" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="579.287 249.893 0"/>
          <Point WireName="2:I2_f2" Position="391.292 236.759 0"/>
          <Point WireName="3:J2_j2" Position="263.27 230.319 0"/>
          <Point WireName="4:E3_e3" Position="579.492 317.719 0"/>
          <Point WireName="5:F3_j3" Position="426.672 310.375 0"/>
          <Point WireName="6:K3_k3" Position="196.532 298.479 0"/>
          <Point WireName="7:E4_e4" Position="574.752 384.136 0"/>
          <Point WireName="8:J4_f4" Position="334.488 371 0"/>
          <Point WireName="9:K4_k4" Position="192.745 365.088 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="391.292 236.759 0 1" PositionInProbeFrame="29.0534 15.6518 -1.72708 1"/>
          <MiddleWire PositionInImageFrame="426.672 310.375 0 1" PositionInProbeFrame="34.163 13.0205 -2.44613 1"/>
          <MiddleWire PositionInImageFrame="334.488 371 0 1" PositionInProbeFrame="38.8762 20.2799 -1.68163 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.583421"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.95848"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.08914"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-9.71155 4.62629"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-6.6956 1.19116"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-5.74409 1.29905"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-7.48908 2.51501"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-19.346 2.3286"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-6.46716 2.77176"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-10.2122 -1.00562"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-3.32543 -1.59286"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-8.23703 -0.556792"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="426.417" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="426.417386"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="14" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="578.947 249.429 0"/>
          <Point WireName="2:I2_f2" Position="392.068 236.123 0"/>
          <Point WireName="3:J2_j2" Position="263.344 229.447 0"/>
          <Point WireName="4:E3_e3" Position="579.034 317.36 0"/>
          <Point WireName="5:F3_j3" Position="425.916 309.663 0"/>
          <Point WireName="6:K3_k3" Position="196.607 297.543 0"/>
          <Point WireName="7:E4_e4" Position="574.382 383.794 0"/>
          <Point WireName="8:J4_f4" Position="335.206 370.492 0"/>
          <Point WireName="9:K4_k4" Position="193.074 364.252 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="392.068 236.123 0 1" PositionInProbeFrame="29.1299 15.6313 -1.7468 1"/>
          <MiddleWire PositionInImageFrame="425.916 309.663 0 1" PositionInProbeFrame="34.2467 13.1181 -2.36276 1"/>
          <MiddleWire PositionInImageFrame="335.206 370.492 0 1" PositionInProbeFrame="38.9565 20.2899 -1.62087 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.540038"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.83064"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.01285"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-9.4277 2.98394"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-6.04336 -0.527592"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-5.08092 -0.528122"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-7.25861 0.991723"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-18.3438 0.606432"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-5.74708 0.938852"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-9.82908 -2.49679"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-2.85871 -3.12803"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-7.19835 -2.275"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="426.496" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="426.496386"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="15" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="579.107 248.61 0"/>
          <Point WireName="2:I2_f2" Position="393.213 235.699 0"/>
          <Point WireName="3:J2_j2" Position="264.211 228.786 0"/>
          <Point WireName="4:E3_e3" Position="579.168 316.447 0"/>
          <Point WireName="5:F3_j3" Position="425.635 309.154 0"/>
          <Point WireName="6:K3_k3" Position="197.197 296.888 0"/>
          <Point WireName="7:E4_e4" Position="574.636 382.916 0"/>
          <Point WireName="8:J4_f4" Position="336.382 370.161 0"/>
          <Point WireName="9:K4_k4" Position="194.013 363.529 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="393.213 235.699 0 1" PositionInProbeFrame="29.1718 15.745 -1.46604 1"/>
          <MiddleWire PositionInImageFrame="425.635 309.154 0 1" PositionInProbeFrame="34.2891 13.3293 -2.04501 1"/>
          <MiddleWire PositionInImageFrame="336.382 370.161 0 1" PositionInProbeFrame="38.9983 20.4206 -1.29182 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.393343"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.45386"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.654935"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-7.4084 1.9139"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-5.02365 -1.1836"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-2.39215 -1.23584"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-5.20275 -0.148889"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-13.8648 0.109427"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-3.27862 0.301789"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-7.58927 -3.57847"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-2.36764 -3.64304"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-4.3167 -2.95687"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="426.574" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="426.573943"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="16" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="579.212 247.645 0"/>
          <Point WireName="2:I2_f2" Position="393.384 235.388 0"/>
          <Point WireName="3:J2_j2" Position="263.935 229.532 0"/>
          <Point WireName="4:E3_e3" Position="579.375 315.497 0"/>
          <Point WireName="5:F3_j3" Position="424.176 308.568 0"/>
          <Point WireName="6:K3_k3" Position="197.135 298.046 0"/>
          <Point WireName="7:E4_e4" Position="575.224 381.841 0"/>
          <Point WireName="8:J4_f4" Position="336.115 370.274 0"/>
          <Point WireName="9:K4_k4" Position="193.624 364.74 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="393.384 235.388 0 1" PositionInProbeFrame="29.253 15.6899 -1.34825 1"/>
          <MiddleWire PositionInImageFrame="424.176 308.568 0 1" PositionInProbeFrame="34.3422 13.4123 -2.12126 1"/>
          <MiddleWire PositionInImageFrame="336.115 370.274 0 1" PositionInProbeFrame="39.0838 20.4198 -1.07347 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.524882"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.50785"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.595997"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-7.84271 -0.127383"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-6.15086 -2.46134"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-3.21177 -1.31092"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-5.48873 -2.16286"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-14.7339 -1.36765"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-3.83921 0.70176"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-7.44761 -5.70588"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-4.13324 -4.44402"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-5.15817 -2.4918"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="426.652" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="426.651557"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="17" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="579.922 248.491 0"/>
          <Point WireName="2:I2_f2" Position="393.512 235.864 0"/>
          <Point WireName="3:J2_j2" Position="264.651 229.449 0"/>
          <Point WireName="4:E3_e3" Position="580.114 316.33 0"/>
          <Point WireName="5:F3_j3" Position="426.643 309.03 0"/>
          <Point WireName="6:K3_k3" Position="198.056 297.729 0"/>
          <Point WireName="7:E4_e4" Position="575.994 382.723 0"/>
          <Point WireName="8:J4_f4" Position="336.65 370.459 0"/>
          <Point WireName="9:K4_k4" Position="194.416 364.722 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="393.512 235.864 0 1" PositionInProbeFrame="29.3376 15.8949 -1.17846 1"/>
          <MiddleWire PositionInImageFrame="426.643 309.03 0 1" PositionInProbeFrame="34.4541 13.4511 -1.80228 1"/>
          <MiddleWire PositionInImageFrame="336.65 370.459 0 1" PositionInProbeFrame="39.1598 20.5979 -0.988106 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.56124"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.16349"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.463248"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-5.23972 -0.289024"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-4.42299 -2.9787"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-0.630753 -2.35226"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-2.82716 -2.33569"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-9.93983 -1.86692"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-1.02959 -0.562156"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-4.72661 -5.82857"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-2.00494 -5.24421"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-2.44954 -3.45555"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="426.731" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="426.730529"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="18" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="580.042 248.282 0"/>
          <Point WireName="2:I2_f2" Position="395.634 235.073 0"/>
          <Point WireName="3:J2_j2" Position="265.867 228.895 0"/>
          <Point WireName="4:E3_e3" Position="580.071 316.265 0"/>
          <Point WireName="5:F3_j3" Position="425.35 308.56 0"/>
          <Point WireName="6:K3_k3" Position="198.959 297.35 0"/>
          <Point WireName="7:E4_e4" Position="576.624 381.9 0"/>
          <Point WireName="8:J4_f4" Position="338.936 369.821 0"/>
          <Point WireName="9:K4_k4" Position="195.194 364.387 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="395.634 235.073 0 1" PositionInProbeFrame="29.2926 15.9112 -1.25701 1"/>
          <MiddleWire PositionInImageFrame="425.35 308.56 0 1" PositionInProbeFrame="34.3977 13.7045 -1.86738 1"/>
          <MiddleWire PositionInImageFrame="338.936 369.821 0 1" PositionInProbeFrame="39.1169 20.6053 -1.03062 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.468667"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.19269"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.41544"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-3.48228 -0.0224256"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-1.68603 -3.25184"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="2.19714 -2.26629"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-1.18828 -1.91665"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-8.10588 -1.69974"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="1.52571 -0.26019"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-2.36937 -6.15838"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="0.651566 -5.33675"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="0.0264276 -3.10031"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="426.808" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="426.807857"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="19" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="581.001 247.788 0"/>
          <Point WireName="2:I2_f2" Position="397.594 235.182 0"/>
          <Point WireName="3:J2_j2" Position="265.961 228.637 0"/>
          <Point WireName="4:E3_e3" Position="580.946 315.941 0"/>
          <Point WireName="5:F3_j3" Position="424.861 308.534 0"/>
          <Point WireName="6:K3_k3" Position="200.624 294.576 0"/>
          <Point WireName="7:E4_e4" Position="577.573 380.481 0"/>
          <Point WireName="8:J4_f4" Position="341.134 369.802 0"/>
          <Point WireName="9:K4_k4" Position="195.307 364.204 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="397.594 235.182 0 1" PositionInProbeFrame="29.284 15.7038 -1.51212 1"/>
          <MiddleWire PositionInImageFrame="424.861 308.534 0 1" PositionInProbeFrame="34.3809 13.7508 -2.06466 1"/>
          <MiddleWire PositionInImageFrame="341.134 369.802 0 1" PositionInProbeFrame="39.1128 20.3841 -1.24456 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.273429"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.38504"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.559794"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-3.4175 -0.720694"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-0.871913 -3.31275"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="1.3834 -2.64696"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-1.18436 -2.4437"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-9.11895 -1.87278"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="2.30367 -3.13963"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-2.26928 -7.77944"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="1.68005 -5.51298"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-0.724579 -3.38784"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="426.886" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="426.885914"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="20" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="581.265 247.092 0"/>
          <Point WireName="2:I2_f2" Position="398.443 235.236 0"/>
          <Point WireName="3:J2_j2" Position="265.631 228.013 0"/>
          <Point WireName="4:E3_e3" Position="581.493 316.366 0"/>
          <Point WireName="5:F3_j3" Position="422.502 308.107 0"/>
          <Point WireName="6:K3_k3" Position="201.014 293.245 0"/>
          <Point WireName="7:E4_e4" Position="578.941 379.426 0"/>
          <Point WireName="8:J4_f4" Position="342.519 370.059 0"/>
          <Point WireName="9:K4_k4" Position="195.245 363.147 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="398.443 235.236 0 1" PositionInProbeFrame="29.2647 15.6487 -1.52391 1"/>
          <MiddleWire PositionInImageFrame="422.502 308.107 0 1" PositionInProbeFrame="34.3151 13.9802 -2.33249 1"/>
          <MiddleWire PositionInImageFrame="342.519 370.059 0 1" PositionInProbeFrame="39.0998 20.3349 -1.20689 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.242141"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.62769"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.511372"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-2.84778 -1.09648"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-0.63842 -2.99596"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="1.3488 -2.96541"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-0.326104 -1.70576"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-9.88315 -1.92306"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="2.99104 -4.17426"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-0.585369 -8.52865"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="2.20337 -5.02347"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-0.484642 -4.1555"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="426.966" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="426.965514"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="21" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="581.026 246.946 0"/>
          <Point WireName="2:I2_f2" Position="399.356 234.78 0"/>
          <Point WireName="3:J2_j2" Position="267.034 228.055 0"/>
          <Point WireName="4:E3_e3" Position="582.013 316.38 0"/>
          <Point WireName="5:F3_j3" Position="421.158 307.32 0"/>
          <Point WireName="6:K3_k3" Position="200.641 293.047 0"/>
          <Point WireName="7:E4_e4" Position="579.099 379.577 0"/>
          <Point WireName="8:J4_f4" Position="343.059 370.253 0"/>
          <Point WireName="9:K4_k4" Position="195.511 361.969 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="399.356 234.78 0 1" PositionInProbeFrame="29.2476 15.6319 -1.5755 1"/>
          <MiddleWire PositionInImageFrame="421.158 307.32 0 1" PositionInProbeFrame="34.2665 14.0827 -2.59244 1"/>
          <MiddleWire PositionInImageFrame="343.059 370.253 0 1" PositionInProbeFrame="39.0824 20.3018 -1.28026 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.244454"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.86755"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.555477"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-3.07536 -1.0316"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="0.347937 -3.27787"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="2.75378 -2.78182"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="0.200173 -1.48434"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-11.3147 -2.54036"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="2.61363 -4.24883"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-0.424743 -8.17409"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="2.8565 -4.67198"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-0.227916 -5.21364"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="427.043" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="427.043186"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="22" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="580.408 247.368 0"/>
          <Point WireName="2:I2_f2" Position="401.335 234.239 0"/>
          <Point WireName="3:J2_j2" Position="268.167 228.068 0"/>
          <Point WireName="4:E3_e3" Position="581.855 316.778 0"/>
          <Point WireName="5:F3_j3" Position="420.057 307.147 0"/>
          <Point WireName="6:K3_k3" Position="201.061 292.489 0"/>
          <Point WireName="7:E4_e4" Position="578.28 380.279 0"/>
          <Point WireName="8:J4_f4" Position="343.532 370.263 0"/>
          <Point WireName="9:K4_k4" Position="196.107 361.046 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="401.335 234.239 0 1" PositionInProbeFrame="29.2069 15.396 -1.87869 1"/>
          <MiddleWire PositionInImageFrame="420.057 307.147 0 1" PositionInProbeFrame="34.2256 14.0676 -2.77254 1"/>
          <MiddleWire PositionInImageFrame="343.532 370.263 0 1" PositionInProbeFrame="39.0656 20.1664 -1.34685 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.368341"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.04072"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.623048"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-4.88783 -0.326154"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="1.10151 -3.60521"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="2.67197 -2.60557"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-1.15788 -0.816251"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-13.6025 -2.4977"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="1.80876 -4.67969"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-2.45028 -7.21513"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="2.16708 -4.49157"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-0.862327 -6.02305"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="427.122" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="427.121886"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="23" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="580.23 247.062 0"/>
          <Point WireName="2:I2_f2" Position="404 234.012 0"/>
          <Point WireName="3:J2_j2" Position="268.935 227.884 0"/>
          <Point WireName="4:E3_e3" Position="582.614 316.148 0"/>
          <Point WireName="5:F3_j3" Position="420.028 306.98 0"/>
          <Point WireName="6:K3_k3" Position="201.61 292.409 0"/>
          <Point WireName="7:E4_e4" Position="577.773 380.404 0"/>
          <Point WireName="8:J4_f4" Position="344.726 370.123 0"/>
          <Point WireName="9:K4_k4" Position="196.375 360.983 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="404 234.012 0 1" PositionInProbeFrame="29.1712 15.1124 -2.22149 1"/>
          <MiddleWire PositionInImageFrame="420.028 306.98 0 1" PositionInProbeFrame="34.2162 14.0452 -2.75004 1"/>
          <MiddleWire PositionInImageFrame="344.726 370.123 0 1" PositionInProbeFrame="39.0567 19.9912 -1.40429 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.688841"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.01788"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.703138"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.04582 -0.522687"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="2.18374 -3.7348"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="2.44587 -2.64425"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-1.36553 -1.34345"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-13.7693 -2.5011"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="1.37513 -4.61434"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-3.90892 -6.99326"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="1.65188 -4.54744"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-1.56219 -5.94632"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="427.199" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="427.199243"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="24" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="579.799 246.921 0"/>
          <Point WireName="2:I2_f2" Position="403.951 234.247 0"/>
          <Point WireName="3:J2_j2" Position="267.584 227.553 0"/>
          <Point WireName="4:E3_e3" Position="582.454 315.854 0"/>
          <Point WireName="5:F3_j3" Position="419.305 306.806 0"/>
          <Point WireName="6:K3_k3" Position="201.064 292.15 0"/>
          <Point WireName="7:E4_e4" Position="577.427 380.518 0"/>
          <Point WireName="8:J4_f4" Position="345.513 369.678 0"/>
          <Point WireName="9:K4_k4" Position="196.247 359.984 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="403.951 234.247 0 1" PositionInProbeFrame="29.145 15.0585 -2.28334 1"/>
          <MiddleWire PositionInImageFrame="419.305 306.806 0 1" PositionInProbeFrame="34.1984 14.105 -2.67879 1"/>
          <MiddleWire PositionInImageFrame="345.513 369.678 0 1" PositionInProbeFrame="39.035 19.9357 -1.42337 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.749385"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.93881"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.723426"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.14354 -0.313138"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="1.81395 -3.20359"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="1.42121 -2.65966"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-1.18917 -1.2795"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-13.2225 -2.28355"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="1.15688 -4.55727"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-3.91783 -6.51475"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="1.89686 -4.70105"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-1.3617 -6.62284"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="427.277" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="427.276571"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="25" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="579.404 246.3 0"/>
          <Point WireName="2:I2_f2" Position="403.62 234.353 0"/>
          <Point WireName="3:J2_j2" Position="266.583 228.135 0"/>
          <Point WireName="4:E3_e3" Position="582.21 314.779 0"/>
          <Point WireName="5:F3_j3" Position="418.248 306.607 0"/>
          <Point WireName="6:K3_k3" Position="200.506 292.848 0"/>
          <Point WireName="7:E4_e4" Position="578.137 380.246 0"/>
          <Point WireName="8:J4_f4" Position="345.71 369.653 0"/>
          <Point WireName="9:K4_k4" Position="195.816 360.563 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="403.62 234.353 0 1" PositionInProbeFrame="29.1775 15.0825 -2.13944 1"/>
          <MiddleWire PositionInImageFrame="418.248 306.607 0 1" PositionInProbeFrame="34.2238 14.2141 -2.55299 1"/>
          <MiddleWire PositionInImageFrame="345.71 369.653 0 1" PositionInProbeFrame="39.0715 19.9859 -1.21521 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.621204"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.79865"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.552984"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-5.91694 -1.13134"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="0.995035 -3.35968"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="1.02533 -2.28565"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-0.797497 -2.53879"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-12.0626 -2.587"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="1.21332 -4.05594"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-2.55696 -6.95857"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="1.25156 -4.98373"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-1.16345 -6.22718"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="427.355" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="427.355257"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="26" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="578.471 246.746 0"/>
          <Point WireName="2:I2_f2" Position="403.076 234.563 0"/>
          <Point WireName="3:J2_j2" Position="265.985 227.862 0"/>
          <Point WireName="4:E3_e3" Position="582.003 315.121 0"/>
          <Point WireName="5:F3_j3" Position="417.687 306.805 0"/>
          <Point WireName="6:K3_k3" Position="200.303 292.428 0"/>
          <Point WireName="7:E4_e4" Position="577.588 380.205 0"/>
          <Point WireName="8:J4_f4" Position="346.193 369.324 0"/>
          <Point WireName="9:K4_k4" Position="195.736 359.991 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="403.076 234.563 0 1" PositionInProbeFrame="29.1572 14.9033 -1.89618 1"/>
          <MiddleWire PositionInImageFrame="417.687 306.805 0 1" PositionInProbeFrame="34.2005 14.0812 -2.31678 1"/>
          <MiddleWire PositionInImageFrame="346.193 369.324 0 1" PositionInProbeFrame="39.0419 19.767 -1.03386 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.53428"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.58447"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.520931"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-9.09972 -0.0915387"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-3.0966 -2.51556"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-1.83576 -1.77358"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-3.21151 -1.58445"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-12.9814 -1.58656"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-1.21146 -3.63477"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-5.27015 -6.36869"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-2.20777 -4.63577"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-3.42251 -5.93986"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="427.433" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="427.433300"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="27" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="578.921 245.88 0"/>
          <Point WireName="2:I2_f2" Position="402.594 234.338 0"/>
          <Point WireName="3:J2_j2" Position="265.858 227.823 0"/>
          <Point WireName="4:E3_e3" Position="581.791 314.174 0"/>
          <Point WireName="5:F3_j3" Position="416.904 306.512 0"/>
          <Point WireName="6:K3_k3" Position="200.203 292.601 0"/>
          <Point WireName="7:E4_e4" Position="578.069 379.409 0"/>
          <Point WireName="8:J4_f4" Position="346.838 368.779 0"/>
          <Point WireName="9:K4_k4" Position="195.641 360.282 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="402.594 234.338 0 1" PositionInProbeFrame="29.2257 14.9503 -1.64163 1"/>
          <MiddleWire PositionInImageFrame="416.904 306.512 0 1" PositionInProbeFrame="34.2453 14.1164 -2.28115 1"/>
          <MiddleWire PositionInImageFrame="346.838 368.779 0 1" PositionInProbeFrame="39.0926 19.7189 -0.973017 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.462976"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.54224"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.555528"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-8.87557 -1.60855"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-4.39858 -3.37493"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-2.19529 -2.37831"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-3.62965 -3.17547"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-13.1307 -2.43712"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-1.52547 -4.00383"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-4.97546 -7.80205"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-2.55213 -5.79956"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-3.71204 -6.1847"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="427.511" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="427.511186"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="28" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="579.695 245.689 0"/>
          <Point WireName="2:I2_f2" Position="402.338 234.005 0"/>
          <Point WireName="3:J2_j2" Position="266.294 227.319 0"/>
          <Point WireName="4:E3_e3" Position="581.953 313.989 0"/>
          <Point WireName="5:F3_j3" Position="416.192 306.213 0"/>
          <Point WireName="6:K3_k3" Position="200.33 292.36 0"/>
          <Point WireName="7:E4_e4" Position="577.709 379.335 0"/>
          <Point WireName="8:J4_f4" Position="347.426 368.054 0"/>
          <Point WireName="9:K4_k4" Position="196.174 360.092 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="402.338 234.005 0 1" PositionInProbeFrame="29.2857 15.1146 -1.36748 1"/>
          <MiddleWire PositionInImageFrame="416.192 306.213 0 1" PositionInProbeFrame="34.2718 14.2604 -2.31476 1"/>
          <MiddleWire PositionInImageFrame="347.426 368.054 0 1" PositionInProbeFrame="39.1335 19.7716 -0.928586 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.466076"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.55068"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.567235"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-7.09037 -2.25334"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-4.15122 -4.22353"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-0.760851 -3.39767"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-2.45408 -3.80859"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-12.1076 -3.17493"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-0.400522 -4.76759"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-4.31949 -8.31852"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-1.62085 -7.04784"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-2.17841 -6.89074"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="427.59" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="427.589714"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="29" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="581.406 245.7 0"/>
          <Point WireName="2:I2_f2" Position="403.567 234.164 0"/>
          <Point WireName="3:J2_j2" Position="266.109 227.552 0"/>
          <Point WireName="4:E3_e3" Position="582.236 313.641 0"/>
          <Point WireName="5:F3_j3" Position="414.102 306.155 0"/>
          <Point WireName="6:K3_k3" Position="200.087 292.92 0"/>
          <Point WireName="7:E4_e4" Position="577.276 379.401 0"/>
          <Point WireName="8:J4_f4" Position="349.438 367.694 0"/>
          <Point WireName="9:K4_k4" Position="196.184 360.36 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="403.567 234.164 0 1" PositionInProbeFrame="29.1736 14.9886 -1.2295 1"/>
          <MiddleWire PositionInImageFrame="414.102 306.155 0 1" PositionInProbeFrame="34.123 14.3348 -2.39696 1"/>
          <MiddleWire PositionInImageFrame="349.438 367.694 0 1" PositionInProbeFrame="39.0063 19.5107 -0.991322 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.488314"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.63197"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.559436"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.45251 -0.410819"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-5.26422 -2.31365"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-2.02854 -1.35604"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-3.23834 -2.31606"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-13.4698 -1.30643"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-1.72268 -2.39462"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-5.81468 -6.40344"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-2.36929 -5.66646"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-3.24232 -4.80143"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="427.667" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="427.667486"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="30" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="581.83 245.89 0"/>
          <Point WireName="2:I2_f2" Position="404.756 234.169 0"/>
          <Point WireName="3:J2_j2" Position="267.033 227.642 0"/>
          <Point WireName="4:E3_e3" Position="582.41 313.362 0"/>
          <Point WireName="5:F3_j3" Position="413.463 305.913 0"/>
          <Point WireName="6:K3_k3" Position="201.359 293.56 0"/>
          <Point WireName="7:E4_e4" Position="576.615 378.995 0"/>
          <Point WireName="8:J4_f4" Position="352.165 367.496 0"/>
          <Point WireName="9:K4_k4" Position="197.522 360.428 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="404.756 234.169 0 1" PositionInProbeFrame="29.1577 14.9698 -1.21257 1"/>
          <MiddleWire PositionInImageFrame="413.463 305.913 0 1" PositionInProbeFrame="34.0867 14.449 -2.49223 1"/>
          <MiddleWire PositionInImageFrame="352.165 367.496 0 1" PositionInProbeFrame="38.9732 19.3409 -1.20726 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.448031"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.7082"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.651597"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-5.79477 0.06883"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-4.40446 -2.06498"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-0.87543 -1.00415"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-2.83163 -2.30072"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-13.0746 -1.22402"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-0.22159 -1.49196"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-6.24233 -6.50798"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-0.171044 -5.62337"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-1.67512 -4.46482"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="427.747" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="427.746743"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="31" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="583.286 246.199 0"/>
          <Point WireName="2:I2_f2" Position="406.635 234.739 0"/>
          <Point WireName="3:J2_j2" Position="268.167 228.087 0"/>
          <Point WireName="4:E3_e3" Position="583.652 313.883 0"/>
          <Point WireName="5:F3_j3" Position="414.133 306.235 0"/>
          <Point WireName="6:K3_k3" Position="202.831 294.174 0"/>
          <Point WireName="7:E4_e4" Position="577.9 379.185 0"/>
          <Point WireName="8:J4_f4" Position="353.936 367.948 0"/>
          <Point WireName="9:K4_k4" Position="199.076 360.556 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="406.635 234.739 0 1" PositionInProbeFrame="29.2552 14.9456 -1.26634 1"/>
          <MiddleWire PositionInImageFrame="414.133 306.235 0 1" PositionInProbeFrame="34.1801 14.5283 -2.52808 1"/>
          <MiddleWire PositionInImageFrame="353.936 367.948 0 1" PositionInProbeFrame="39.0774 19.3433 -1.18387 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.374965"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.7348"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.644085"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-4.01767 -1.00998"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-2.49663 -2.91122"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="0.579579 -1.96961"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-1.26901 -3.1608"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-11.661 -2.27278"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="1.56843 -2.28837"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-4.63918 -7.69467"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="1.51149 -6.58746"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="0.195708 -5.74232"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="427.824" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="427.823857"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="32" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="584.787 245.791 0"/>
          <Point WireName="2:I2_f2" Position="408.095 235.126 0"/>
          <Point WireName="3:J2_j2" Position="269.499 229.007 0"/>
          <Point WireName="4:E3_e3" Position="585.595 313.659 0"/>
          <Point WireName="5:F3_j3" Position="415.982 306.574 0"/>
          <Point WireName="6:K3_k3" Position="204.497 295.109 0"/>
          <Point WireName="7:E4_e4" Position="579.384 378.728 0"/>
          <Point WireName="8:J4_f4" Position="355.42 368.686 0"/>
          <Point WireName="9:K4_k4" Position="200.968 362.093 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="408.095 235.126 0 1" PositionInProbeFrame="29.1259 15.0347 -1.25314 1"/>
          <MiddleWire PositionInImageFrame="415.982 306.574 0 1" PositionInProbeFrame="34.0528 14.6209 -2.49643 1"/>
          <MiddleWire PositionInImageFrame="355.42 368.686 0 1" PositionInProbeFrame="38.9523 19.4586 -1.11866 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.310648"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.73577"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.481494"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-1.27753 0.409745"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-0.0517645 -0.732915"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="3.1529 0.737866"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.90437 -1.5539"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-8.21234 -0.102184"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="4.46924 0.430048"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-1.93203 -6.31632"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="3.8652 -4.06067"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="3.31406 -2.41653"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="427.902" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="427.901857"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="33" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="586.617 246.536 0"/>
          <Point WireName="2:I2_f2" Position="409.397 235.318 0"/>
          <Point WireName="3:J2_j2" Position="270.841 229.743 0"/>
          <Point WireName="4:E3_e3" Position="587.061 314.181 0"/>
          <Point WireName="5:F3_j3" Position="417.469 306.797 0"/>
          <Point WireName="6:K3_k3" Position="205.97 296.299 0"/>
          <Point WireName="7:E4_e4" Position="581.28 379.645 0"/>
          <Point WireName="8:J4_f4" Position="355.976 368.901 0"/>
          <Point WireName="9:K4_k4" Position="202.623 362.735 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="409.397 235.318 0 1" PositionInProbeFrame="29.1431 14.9752 -1.05617 1"/>
          <MiddleWire PositionInImageFrame="417.469 306.797 0 1" PositionInProbeFrame="34.0654 14.5347 -2.35797 1"/>
          <MiddleWire PositionInImageFrame="355.976 368.901 0 1" PositionInProbeFrame="38.9791 19.4804 -0.790957 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.493356"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.61718"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.312613"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-0.666418 1.23374"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-0.572886 -0.525188"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="3.27669 1.49659"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="2.14377 -0.946837"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-7.08952 0.223599"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="4.71581 1.6376"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-1.27199 -5.3089"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="2.36493 -3.84005"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="3.73465 -1.75254"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="427.981" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="427.980843"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="34" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="586.955 247.417 0"/>
          <Point WireName="2:I2_f2" Position="411.166 236.807 0"/>
          <Point WireName="3:J2_j2" Position="271.779 230.903 0"/>
          <Point WireName="4:E3_e3" Position="588.379 315.122 0"/>
          <Point WireName="5:F3_j3" Position="417.756 308.283 0"/>
          <Point WireName="6:K3_k3" Position="206.618 297.322 0"/>
          <Point WireName="7:E4_e4" Position="582.388 380.513 0"/>
          <Point WireName="8:J4_f4" Position="358.916 370.236 0"/>
          <Point WireName="9:K4_k4" Position="203.088 363.759 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="411.166 236.807 0 1" PositionInProbeFrame="29.1106 14.9875 -1.20804 1"/>
          <MiddleWire PositionInImageFrame="417.756 308.283 0 1" PositionInProbeFrame="34.0372 14.6987 -2.39106 1"/>
          <MiddleWire PositionInImageFrame="358.916 370.236 0 1" PositionInProbeFrame="38.9407 19.3967 -1.04595 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.419584"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.716"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.482921"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="1.09912 2.43785"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="2.185 1.22107"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="5.64416 2.90413"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="4.87768 0.326687"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-4.74477 2.03782"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="6.78242 2.90262"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="1.24108 -4.09799"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="6.08958 -2.24905"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="5.60652 -0.476256"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="428.059" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="428.058586"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="35" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="586.893 248.638 0"/>
          <Point WireName="2:I2_f2" Position="411.66 238.33 0"/>
          <Point WireName="3:J2_j2" Position="271.75 232.138 0"/>
          <Point WireName="4:E3_e3" Position="588.189 316.522 0"/>
          <Point WireName="5:F3_j3" Position="417.552 309.808 0"/>
          <Point WireName="6:K3_k3" Position="206.513 298.448 0"/>
          <Point WireName="7:E4_e4" Position="582.171 381.832 0"/>
          <Point WireName="8:J4_f4" Position="359.298 372.044 0"/>
          <Point WireName="9:K4_k4" Position="203.039 365.139 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="411.66 238.33 0 1" PositionInProbeFrame="29.1212 14.8704 -1.07798 1"/>
          <MiddleWire PositionInImageFrame="417.552 309.808 0 1" PositionInProbeFrame="34.0566 14.6354 -2.15207 1"/>
          <MiddleWire PositionInImageFrame="359.298 372.044 0 1" PositionInProbeFrame="38.9549 19.2839 -0.878059 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.479897"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.5097"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.29585"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-0.00655566 3.77594"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="0.522978 2.77749"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="4.57161 4.21112"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="3.63839 1.85039"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-4.42088 3.74731"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="5.62753 4.09823"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-0.0309889 -2.64976"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="3.92356 -0.422413"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="4.50296 0.980156"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="428.136" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="428.135700"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="36" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="586.801 249.803 0"/>
          <Point WireName="2:I2_f2" Position="410.821 239.573 0"/>
          <Point WireName="3:J2_j2" Position="271.532 233.72 0"/>
          <Point WireName="4:E3_e3" Position="588.225 317.686 0"/>
          <Point WireName="5:F3_j3" Position="417.606 311.106 0"/>
          <Point WireName="6:K3_k3" Position="206.266 300 0"/>
          <Point WireName="7:E4_e4" Position="581.619 382.972 0"/>
          <Point WireName="8:J4_f4" Position="358.284 373.324 0"/>
          <Point WireName="9:K4_k4" Position="202.571 366.707 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="410.821 239.573 0 1" PositionInProbeFrame="29.1418 14.915 -0.81914 1"/>
          <MiddleWire PositionInImageFrame="417.606 311.106 0 1" PositionInProbeFrame="34.069 14.6047 -2.00863 1"/>
          <MiddleWire PositionInImageFrame="358.284 373.324 0 1" PositionInProbeFrame="38.9715 19.3074 -0.678433 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.714746"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.41213"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.15127"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-0.441714 5.08126"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-1.21016 4.04259"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="4.00967 5.76983"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="3.30763 3.15913"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-3.94733 5.14891"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="5.01358 5.59892"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-0.973239 -1.36086"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="1.78002 0.851913"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="3.64322 2.50077"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="428.215" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="428.214643"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="37" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="587.022 251.515 0"/>
          <Point WireName="2:I2_f2" Position="411.182 240.483 0"/>
          <Point WireName="3:J2_j2" Position="271.052 234.755 0"/>
          <Point WireName="4:E3_e3" Position="588.18 319.259 0"/>
          <Point WireName="5:F3_j3" Position="417.668 311.984 0"/>
          <Point WireName="6:K3_k3" Position="205.95 300.726 0"/>
          <Point WireName="7:E4_e4" Position="581.875 384.634 0"/>
          <Point WireName="8:J4_f4" Position="357.758 374.23 0"/>
          <Point WireName="9:K4_k4" Position="202.193 367.48 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="411.182 240.483 0 1" PositionInProbeFrame="29.1531 14.7775 -0.918476 1"/>
          <MiddleWire PositionInImageFrame="417.668 311.984 0 1" PositionInProbeFrame="34.0935 14.4966 -1.96955 1"/>
          <MiddleWire PositionInImageFrame="357.758 374.23 0 1" PositionInProbeFrame="38.9975 19.2507 -0.613435 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.614381"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.38826"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.114705"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-1.39156 6.62373"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-1.98053 4.70085"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="2.35015 6.48162"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="2.0739 4.56299"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-5.13279 5.77587"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.49898 5.97057"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-1.922 0.132888"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="0.118009 1.48356"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="2.05072 2.91922"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="428.293" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="428.292543"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="38" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="587.003 252.79 0"/>
          <Point WireName="2:I2_f2" Position="411.543 241.605 0"/>
          <Point WireName="3:J2_j2" Position="271.874 235.523 0"/>
          <Point WireName="4:E3_e3" Position="588.1 320.783 0"/>
          <Point WireName="5:F3_j3" Position="417.964 313.064 0"/>
          <Point WireName="6:K3_k3" Position="206.491 301.869 0"/>
          <Point WireName="7:E4_e4" Position="581.824 385.879 0"/>
          <Point WireName="8:J4_f4" Position="359.3 375.189 0"/>
          <Point WireName="9:K4_k4" Position="203.053 367.606 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="411.543 241.605 0 1" PositionInProbeFrame="29.1701 14.71 -0.907384 1"/>
          <MiddleWire PositionInImageFrame="417.964 313.064 0 1" PositionInProbeFrame="34.1108 14.4111 -1.96165 1"/>
          <MiddleWire PositionInImageFrame="359.3 375.189 0 1" PositionInProbeFrame="39.0043 19.0723 -0.785692 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.641501"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.41613"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.237293"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-2.37604 7.83898"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-2.50837 5.61634"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="2.20662 6.91409"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="0.985845 6.02208"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-5.95606 6.64458"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.03155 6.71841"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-3.02501 1.30754"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="0.739643 2.18495"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="1.85877 2.6455"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="428.371" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="428.370829"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="39" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="586.946 253.821 0"/>
          <Point WireName="2:I2_f2" Position="413.464 241.779 0"/>
          <Point WireName="3:J2_j2" Position="271.399 235.532 0"/>
          <Point WireName="4:E3_e3" Position="588.53 321.619 0"/>
          <Point WireName="5:F3_j3" Position="417.932 313.34 0"/>
          <Point WireName="6:K3_k3" Position="207.251 301.443 0"/>
          <Point WireName="7:E4_e4" Position="582.109 386.658 0"/>
          <Point WireName="8:J4_f4" Position="361.499 375.335 0"/>
          <Point WireName="9:K4_k4" Position="203.28 367.446 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="413.464 241.779 0 1" PositionInProbeFrame="29.1709 14.3459 -1.21866 1"/>
          <MiddleWire PositionInImageFrame="417.932 313.34 0 1" PositionInProbeFrame="34.1353 14.2863 -1.92405 1"/>
          <MiddleWire PositionInImageFrame="361.499 375.335 0 1" PositionInProbeFrame="39.0232 18.7301 -0.951071 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.457137"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.38457"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.434796"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-4.61331 8.74212"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-3.30571 5.46557"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-0.457648 6.48496"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-0.805018 6.72712"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-7.46239 6.66917"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="1.55895 5.78941"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-5.00185 1.95268"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="0.0038561 1.9432"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-0.187342 1.97908"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="428.448" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="428.447886"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="40" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="586.704 253.278 0"/>
          <Point WireName="2:I2_f2" Position="415.868 241.277 0"/>
          <Point WireName="3:J2_j2" Position="272.69 234.385 0"/>
          <Point WireName="4:E3_e3" Position="588.621 320.636 0"/>
          <Point WireName="5:F3_j3" Position="417.057 312.493 0"/>
          <Point WireName="6:K3_k3" Position="208.845 300.696 0"/>
          <Point WireName="7:E4_e4" Position="583.099 385.79 0"/>
          <Point WireName="8:J4_f4" Position="365.333 375.635 0"/>
          <Point WireName="9:K4_k4" Position="204.725 367.9 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="415.868 241.277 0 1" PositionInProbeFrame="29.2603 14.181 -1.61081 1"/>
          <MiddleWire PositionInImageFrame="417.057 312.493 0 1" PositionInProbeFrame="34.2205 14.4008 -2.2067 1"/>
          <MiddleWire PositionInImageFrame="365.333 375.635 0 1" PositionInProbeFrame="39.1149 18.5006 -1.36884 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.35883"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.57167"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.820165"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-4.80228 6.5669"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-0.693658 3.27036"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="0.871987 3.57974"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-0.668532 4.111"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-8.52331 4.11315"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.18101 3.25747"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-3.97283 -0.549496"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="4.11305 0.531767"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="1.2784 0.646971"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="428.526" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="428.526129"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="41" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="588.158 253.214 0"/>
          <Point WireName="2:I2_f2" Position="418.81 240.266 0"/>
          <Point WireName="3:J2_j2" Position="274.916 232.945 0"/>
          <Point WireName="4:E3_e3" Position="589.281 320.038 0"/>
          <Point WireName="5:F3_j3" Position="417.57 311.652 0"/>
          <Point WireName="6:K3_k3" Position="209.715 299.98 0"/>
          <Point WireName="7:E4_e4" Position="584.276 385.325 0"/>
          <Point WireName="8:J4_f4" Position="369.429 375.418 0"/>
          <Point WireName="9:K4_k4" Position="205.692 366.702 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="418.81 240.266 0 1" PositionInProbeFrame="29.3794 13.993 -1.81393 1"/>
          <MiddleWire PositionInImageFrame="417.57 311.652 0 1" PositionInProbeFrame="34.3519 14.3289 -2.23647 1"/>
          <MiddleWire PositionInImageFrame="369.429 375.418 0 1" PositionInProbeFrame="39.2158 18.137 -1.82606 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.444839"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.54977"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.30598"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-4.55137 4.59205"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="1.12406 0.391811"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="1.88877 0.299884"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-1.19467 1.60034"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-9.31553 1.39097"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="2.85773 0.71541"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-3.96584 -2.92763"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="7.15466 -1.54124"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="1.06888 -2.37759"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="428.604" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="428.604043"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="42" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="589.232 252.856 0"/>
          <Point WireName="2:I2_f2" Position="420.624 240.276 0"/>
          <Point WireName="3:J2_j2" Position="276.316 234.066 0"/>
          <Point WireName="4:E3_e3" Position="589.747 320.157 0"/>
          <Point WireName="5:F3_j3" Position="416.22 312.05 0"/>
          <Point WireName="6:K3_k3" Position="210.617 300.226 0"/>
          <Point WireName="7:E4_e4" Position="584.695 385.454 0"/>
          <Point WireName="8:J4_f4" Position="371.634 376.016 0"/>
          <Point WireName="9:K4_k4" Position="206.942 367.106 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="420.624 240.276 0 1" PositionInProbeFrame="29.3795 13.948 -1.93033 1"/>
          <MiddleWire PositionInImageFrame="416.22 312.05 0 1" PositionInProbeFrame="34.3178 14.4723 -2.56545 1"/>
          <MiddleWire PositionInImageFrame="371.634 376.016 0 1" PositionInProbeFrame="39.2079 18.0279 -2.03332 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.564435"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.87521"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.53153"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-3.39702 4.0088"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="3.04262 0.266813"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="3.36226 1.35849"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-0.617151 1.49704"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-10.5948 1.64775"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.8623 0.934488"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-3.40417 -3.0184"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="9.5285 -1.04603"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="2.45313 -1.99838"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="428.682" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="428.681914"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="43" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="590.207 252.73 0"/>
          <Point WireName="2:I2_f2" Position="422.776 241.505 0"/>
          <Point WireName="3:J2_j2" Position="276.849 235.81 0"/>
          <Point WireName="4:E3_e3" Position="591.408 320.164 0"/>
          <Point WireName="5:F3_j3" Position="415.802 313.652 0"/>
          <Point WireName="6:K3_k3" Position="211.002 301.637 0"/>
          <Point WireName="7:E4_e4" Position="588.321 385.449 0"/>
          <Point WireName="8:J4_f4" Position="373.286 377.631 0"/>
          <Point WireName="9:K4_k4" Position="207.616 368.509 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="422.776 241.505 0 1" PositionInProbeFrame="29.4512 13.8311 -2.23291 1"/>
          <MiddleWire PositionInImageFrame="415.802 313.652 0 1" PositionInProbeFrame="34.3825 14.5925 -2.80533 1"/>
          <MiddleWire PositionInImageFrame="373.286 377.631 0 1" PositionInProbeFrame="39.3058 18.0769 -1.99533 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.898831"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.13241"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.52103"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-2.19645 2.4609"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="5.48851 0.151548"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="4.11407 1.81628"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.29674 0.0843421"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-10.8631 1.89385"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="4.49176 1.08712"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="0.501352 -4.44143"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="11.5474 -0.749771"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="3.39756 -1.85183"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="428.759" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="428.759343"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="44" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="591.839 252.595 0"/>
          <Point WireName="2:I2_f2" Position="426.829 242.305 0"/>
          <Point WireName="3:J2_j2" Position="277.578 236.02 0"/>
          <Point WireName="4:E3_e3" Position="592.992 319.723 0"/>
          <Point WireName="5:F3_j3" Position="414.343 314.017 0"/>
          <Point WireName="6:K3_k3" Position="212.529 302.65 0"/>
          <Point WireName="7:E4_e4" Position="589.182 385.839 0"/>
          <Point WireName="8:J4_f4" Position="376.79 378.182 0"/>
          <Point WireName="9:K4_k4" Position="208.488 369.725 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="426.829 242.305 0 1" PositionInProbeFrame="29.4381 13.5869 -2.7169 1"/>
          <MiddleWire PositionInImageFrame="414.343 314.017 0 1" PositionInProbeFrame="34.3538 14.8313 -3.16854 1"/>
          <MiddleWire PositionInImageFrame="376.79 378.182 0 1" PositionInProbeFrame="39.3108 17.8801 -2.26454 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.43478"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.49563"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.83174"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-0.260489 1.9227"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="9.27334 0.597572"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="5.14385 1.76652"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="3.21149 -0.74838"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-11.1736 1.98195"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="6.34585 1.87991"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="1.71923 -4.43236"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="14.606 -0.519636"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="4.62402 -0.844997"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="428.837" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="428.837471"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="45" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="592.206 254.224 0"/>
          <Point WireName="2:I2_f2" Position="428.635 243.153 0"/>
          <Point WireName="3:J2_j2" Position="277.603 236.471 0"/>
          <Point WireName="4:E3_e3" Position="593.611 320.812 0"/>
          <Point WireName="5:F3_j3" Position="412.141 314.415 0"/>
          <Point WireName="6:K3_k3" Position="213.27 303.345 0"/>
          <Point WireName="7:E4_e4" Position="589.073 387.28 0"/>
          <Point WireName="8:J4_f4" Position="379.032 379.002 0"/>
          <Point WireName="9:K4_k4" Position="209.246 371.06 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="428.635 243.153 0 1" PositionInProbeFrame="29.4656 13.4217 -2.62133 1"/>
          <MiddleWire PositionInImageFrame="412.141 314.415 0 1" PositionInProbeFrame="34.346 15.0146 -3.20151 1"/>
          <MiddleWire PositionInImageFrame="379.032 379.002 0 1" PositionInProbeFrame="39.3405 17.7059 -2.09934 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.36724"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.51974"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.69723"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-0.479 3.37357"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="8.51699 1.25293"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="4.58312 2.20119"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="3.27511 0.197691"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-11.0924 2.46756"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="6.53192 2.62651"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="1.08586 -3.09867"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="13.5582 0.164588"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="4.85759 0.577585"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="428.916" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="428.915557"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="46" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="593.268 255.745 0"/>
          <Point WireName="2:I2_f2" Position="429.869 243.985 0"/>
          <Point WireName="3:J2_j2" Position="278.945 237.326 0"/>
          <Point WireName="4:E3_e3" Position="594.264 322.251 0"/>
          <Point WireName="5:F3_j3" Position="410.84 315.023 0"/>
          <Point WireName="6:K3_k3" Position="213.796 303.176 0"/>
          <Point WireName="7:E4_e4" Position="589.713 388.918 0"/>
          <Point WireName="8:J4_f4" Position="381.483 379.864 0"/>
          <Point WireName="9:K4_k4" Position="209.689 370.978 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="429.869 243.985 0 1" PositionInProbeFrame="29.5387 13.3947 -2.24261 1"/>
          <MiddleWire PositionInImageFrame="410.84 315.023 0 1" PositionInProbeFrame="34.3803 15.1162 -3.11714 1"/>
          <MiddleWire PositionInImageFrame="381.483 379.864 0 1" PositionInProbeFrame="39.3908 17.509 -1.99198 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.01925"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.43329"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.62117"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-0.117294 4.4462"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="7.30738 1.55712"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="5.22352 2.62687"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="3.23813 1.22329"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-10.5702 2.8034"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="6.36742 2.06835"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="1.04606 -1.83845"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="12.8816 0.535835"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="4.62002 0.142073"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="428.994" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="428.993843"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="47" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="593.525 256.348 0"/>
          <Point WireName="2:I2_f2" Position="430.271 245.542 0"/>
          <Point WireName="3:J2_j2" Position="279.217 238.973 0"/>
          <Point WireName="4:E3_e3" Position="594.063 322.976 0"/>
          <Point WireName="5:F3_j3" Position="409.888 316.625 0"/>
          <Point WireName="6:K3_k3" Position="214.106 303.912 0"/>
          <Point WireName="7:E4_e4" Position="589.196 389.512 0"/>
          <Point WireName="8:J4_f4" Position="381.918 381.498 0"/>
          <Point WireName="9:K4_k4" Position="210.109 371.596 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="430.271 245.542 0 1" PositionInProbeFrame="29.472 13.2969 -2.06045 1"/>
          <MiddleWire PositionInImageFrame="409.888 316.625 0 1" PositionInProbeFrame="34.2971 15.1011 -3.04801 1"/>
          <MiddleWire PositionInImageFrame="381.918 381.498 0 1" PositionInProbeFrame="39.3209 17.3856 -1.83221 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.911016"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.41674"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.51054"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-1.07681 6.25791"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="5.46364 4.28237"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="4.28958 5.50718"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.82064 3.17929"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-11.2372 5.72696"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="5.47236 4.06411"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-0.687246 0.00829672"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="10.6349 3.36138"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="3.83491 2.04024"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="429.071" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="429.071486"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="48" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="594.134 256.534 0"/>
          <Point WireName="2:I2_f2" Position="431.28 245.519 0"/>
          <Point WireName="3:J2_j2" Position="279.595 239.399 0"/>
          <Point WireName="4:E3_e3" Position="594.245 323.101 0"/>
          <Point WireName="5:F3_j3" Position="409.438 316.673 0"/>
          <Point WireName="6:K3_k3" Position="214.517 304.155 0"/>
          <Point WireName="7:E4_e4" Position="589.624 389.766 0"/>
          <Point WireName="8:J4_f4" Position="383.243 381.51 0"/>
          <Point WireName="9:K4_k4" Position="210.388 371.528 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="431.28 245.519 0 1" PositionInProbeFrame="29.5862 13.1761 -1.84563 1"/>
          <MiddleWire PositionInImageFrame="409.438 316.673 0 1" PositionInProbeFrame="34.4055 15.0781 -2.84138 1"/>
          <MiddleWire PositionInImageFrame="383.243 381.51 0 1" PositionInProbeFrame="39.4324 17.2239 -1.64223 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.673981"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.18377"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.3136"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-1.73949 5.252"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="3.81355 2.96128"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="3.40576 4.67736"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="0.717232 2.14317"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-10.9463 4.68419"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="4.61121 3.06905"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-1.55701 -0.868032"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="8.68769 2.09749"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="2.82873 0.766561"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="429.15" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="429.149543"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="49" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="593.848 256.543 0"/>
          <Point WireName="2:I2_f2" Position="431.869 244.559 0"/>
          <Point WireName="3:J2_j2" Position="279.433 238.502 0"/>
          <Point WireName="4:E3_e3" Position="594.892 322.318 0"/>
          <Point WireName="5:F3_j3" Position="407.86 315.952 0"/>
          <Point WireName="6:K3_k3" Position="215.02 303.145 0"/>
          <Point WireName="7:E4_e4" Position="591.003 389.232 0"/>
          <Point WireName="8:J4_f4" Position="385.217 380.681 0"/>
          <Point WireName="9:K4_k4" Position="210.979 370.363 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="431.869 244.559 0 1" PositionInProbeFrame="29.6995 13.0789 -1.59353 1"/>
          <MiddleWire PositionInImageFrame="407.86 315.952 0 1" PositionInProbeFrame="34.4897 15.1969 -2.76784 1"/>
          <MiddleWire PositionInImageFrame="385.217 380.681 0 1" PositionInProbeFrame="39.5475 17.1044 -1.36611 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.372458"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.05789"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.02578"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-2.74456 4.19336"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="1.8312 0.742373"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="2.52762 2.53144"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="0.623654 0.328022"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-10.5885 2.96996"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="4.37626 0.809605"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-0.9424 -2.39773"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="7.30236 0.0169805"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="2.65778 -1.61198"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="429.228" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="429.227714"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="50" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="594.409 256.309 0"/>
          <Point WireName="2:I2_f2" Position="432.325 244.116 0"/>
          <Point WireName="3:J2_j2" Position="278.773 238.227 0"/>
          <Point WireName="4:E3_e3" Position="595.344 322.105 0"/>
          <Point WireName="5:F3_j3" Position="407.061 315.977 0"/>
          <Point WireName="6:K3_k3" Position="214.745 303.116 0"/>
          <Point WireName="7:E4_e4" Position="591.337 388.38 0"/>
          <Point WireName="8:J4_f4" Position="388.266 380.552 0"/>
          <Point WireName="9:K4_k4" Position="210.839 370.284 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="432.325 244.116 0 1" PositionInProbeFrame="29.8279 12.9211 -1.42541 1"/>
          <MiddleWire PositionInImageFrame="407.061 315.977 0 1" PositionInProbeFrame="34.6093 15.1469 -2.63264 1"/>
          <MiddleWire PositionInImageFrame="388.266 380.552 0 1" PositionInProbeFrame="39.6546 16.7289 -1.53168 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.249945"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.89617"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.22216"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-3.87468 2.48014"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-0.553219 -1.25982"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="0.177517 0.735818"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-0.618581 -1.34289"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-11.4254 1.59955"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="2.40719 -0.726732"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-2.30389 -4.68719"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="7.048 -1.65926"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="0.822456 -3.17784"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="429.306" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="429.306157"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="51" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="594.99 255.919 0"/>
          <Point WireName="2:I2_f2" Position="436.223 243.48 0"/>
          <Point WireName="3:J2_j2" Position="280.037 237.355 0"/>
          <Point WireName="4:E3_e3" Position="595.04 322.134 0"/>
          <Point WireName="5:F3_j3" Position="405.747 314.9 0"/>
          <Point WireName="6:K3_k3" Position="214.837 302.477 0"/>
          <Point WireName="7:E4_e4" Position="591.864 387.144 0"/>
          <Point WireName="8:J4_f4" Position="390.143 379.704 0"/>
          <Point WireName="9:K4_k4" Position="211.092 369.988 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="436.223 243.48 0 1" PositionInProbeFrame="29.8024 12.5791 -1.7927 1"/>
          <MiddleWire PositionInImageFrame="405.747 314.9 0 1" PositionInProbeFrame="34.6028 15.1629 -2.59002 1"/>
          <MiddleWire PositionInImageFrame="390.143 379.704 0 1" PositionInProbeFrame="39.657 16.5308 -1.51139 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.6219"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.82602"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.22022"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-4.32634 2.22697"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="1.21772 -1.85259"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="0.387899 -0.0743983"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-1.94832 -1.15862"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-12.2265 0.715381"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="1.44995 -1.3001"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-2.79485 -5.74861"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="6.41151 -2.45779"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="0.0338287 -3.38906"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="429.384" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="429.384186"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="52" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="595.034 255.413 0"/>
          <Point WireName="2:I2_f2" Position="438.018 243.014 0"/>
          <Point WireName="3:J2_j2" Position="280.082 236.698 0"/>
          <Point WireName="4:E3_e3" Position="594.731 322.114 0"/>
          <Point WireName="5:F3_j3" Position="402.566 313.116 0"/>
          <Point WireName="6:K3_k3" Position="214.852 301.443 0"/>
          <Point WireName="7:E4_e4" Position="591.341 386.232 0"/>
          <Point WireName="8:J4_f4" Position="391.246 378.364 0"/>
          <Point WireName="9:K4_k4" Position="210.649 368.776 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="438.018 243.014 0 1" PositionInProbeFrame="29.9398 12.5012 -1.91988 1"/>
          <MiddleWire PositionInImageFrame="402.566 313.116 0 1" PositionInProbeFrame="34.7042 15.4584 -2.85416 1"/>
          <MiddleWire PositionInImageFrame="391.246 378.364 0 1" PositionInProbeFrame="39.8024 16.4815 -1.51143 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.781492"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.02239"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.25417"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-3.41939 -0.274347"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="2.82179 -4.32652"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="1.2731 -2.64716"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-1.3596 -3.15629"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-13.0383 -2.92651"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="2.3353 -4.21607"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-2.38543 -8.62049"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="7.00826 -5.77836"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="0.496073 -6.46646"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="429.463" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="429.463157"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="53" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="595.789 253.46 0"/>
          <Point WireName="2:I2_f2" Position="440.075 241.768 0"/>
          <Point WireName="3:J2_j2" Position="279.749 236.126 0"/>
          <Point WireName="4:E3_e3" Position="595.319 320.652 0"/>
          <Point WireName="5:F3_j3" Position="400.709 311.562 0"/>
          <Point WireName="6:K3_k3" Position="214.439 301.059 0"/>
          <Point WireName="7:E4_e4" Position="591.96 384.563 0"/>
          <Point WireName="8:J4_f4" Position="392.564 377.023 0"/>
          <Point WireName="9:K4_k4" Position="209.65 368.216 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="440.075 241.768 0 1" PositionInProbeFrame="29.978 12.2856 -2.03657 1"/>
          <MiddleWire PositionInImageFrame="400.709 311.562 0 1" PositionInProbeFrame="34.7295 15.5498 -2.90688 1"/>
          <MiddleWire PositionInImageFrame="392.564 377.023 0 1" PositionInProbeFrame="39.8504 16.3062 -1.47248 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.948668"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.05033"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.27292"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-3.4407 -2.78217"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="2.91379 -6.16101"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="0.151228 -3.72093"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-1.52525 -5.15435"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-13.9729 -4.90152"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="1.15316 -5.07425"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-2.49846 -10.8087"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="5.96445 -7.68659"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-1.25069 -7.48176"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="429.542" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="429.541571"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="54" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="595.182 253.706 0"/>
          <Point WireName="2:I2_f2" Position="441.265 242.471 0"/>
          <Point WireName="3:J2_j2" Position="279.499 235.832 0"/>
          <Point WireName="4:E3_e3" Position="594.822 320.99 0"/>
          <Point WireName="5:F3_j3" Position="399.491 311.614 0"/>
          <Point WireName="6:K3_k3" Position="214.949 301.715 0"/>
          <Point WireName="7:E4_e4" Position="590.91 385.097 0"/>
          <Point WireName="8:J4_f4" Position="394.081 376.854 0"/>
          <Point WireName="9:K4_k4" Position="210.234 367.943 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="441.265 242.471 0 1" PositionInProbeFrame="29.9678 12.0713 -2.1417 1"/>
          <MiddleWire PositionInImageFrame="399.491 311.614 0 1" PositionInProbeFrame="34.7174 15.5775 -2.86974 1"/>
          <MiddleWire PositionInImageFrame="394.081 376.854 0 1" PositionInProbeFrame="39.846 16.0981 -1.48481 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.06482"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.00869"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.31455"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-5.00359 -2.41882"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="2.06793 -5.36321"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-1.05601 -3.83247"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-2.9648 -4.68358"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-14.5881 -4.59838"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="0.719308 -4.20539"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-4.4771 -10.1248"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="5.05274 -7.74026"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-1.59584 -7.5262"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="429.62" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="429.620014"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="55" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="594.989 253.694 0"/>
          <Point WireName="2:I2_f2" Position="441.386 243.276 0"/>
          <Point WireName="3:J2_j2" Position="278.704 235.602 0"/>
          <Point WireName="4:E3_e3" Position="594.705 321.036 0"/>
          <Point WireName="5:F3_j3" Position="398.495 311.97 0"/>
          <Point WireName="6:K3_k3" Position="214.499 302.146 0"/>
          <Point WireName="7:E4_e4" Position="590.832 385.706 0"/>
          <Point WireName="8:J4_f4" Position="394.896 377.239 0"/>
          <Point WireName="9:K4_k4" Position="210.128 368.025 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="441.386 243.276 0 1" PositionInProbeFrame="29.8396 12.048 -2.03529 1"/>
          <MiddleWire PositionInImageFrame="398.495 311.97 0 1" PositionInProbeFrame="34.5845 15.6658 -2.73386 1"/>
          <MiddleWire PositionInImageFrame="394.896 377.239 0 1" PositionInProbeFrame="39.7165 16.0595 -1.36533 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.936666"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.8652"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.15747"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-4.85858 -0.488064"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="1.27164 -2.65369"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-1.51843 -2.06587"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-2.72599 -2.67182"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-13.4333 -2.15259"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="0.617648 -1.74408"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-4.18282 -7.5259"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="4.48401 -5.42151"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-1.33653 -5.39009"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="429.698" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="429.697600"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="56" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="593.946 253.658 0"/>
          <Point WireName="2:I2_f2" Position="441.729 243.347 0"/>
          <Point WireName="3:J2_j2" Position="277.791 234.325 0"/>
          <Point WireName="4:E3_e3" Position="594.22 321.389 0"/>
          <Point WireName="5:F3_j3" Position="397.496 311.212 0"/>
          <Point WireName="6:K3_k3" Position="213.501 301.212 0"/>
          <Point WireName="7:E4_e4" Position="590.405 386.043 0"/>
          <Point WireName="8:J4_f4" Position="395.889 376.909 0"/>
          <Point WireName="9:K4_k4" Position="208.974 367.579 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="441.729 243.347 0 1" PositionInProbeFrame="29.8156 11.9987 -1.97375 1"/>
          <MiddleWire PositionInImageFrame="397.496 311.212 0 1" PositionInProbeFrame="34.5732 15.7633 -2.42819 1"/>
          <MiddleWire PositionInImageFrame="395.889 376.909 0 1" PositionInProbeFrame="39.6929 15.9808 -1.27433 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.886848"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.54246"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.07843"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-5.19843 -0.00411024"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="0.658167 -2.15432"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-1.73035 -2.83546"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-2.50179 -1.76532"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-11.3382 -2.24288"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="0.326171 -2.14184"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-3.89462 -6.60442"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="3.86111 -5.29633"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-1.77821 -5.26738"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="429.776" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="429.775757"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="57" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="591.82 253.528 0"/>
          <Point WireName="2:I2_f2" Position="441.121 243.7 0"/>
          <Point WireName="3:J2_j2" Position="275.842 233.747 0"/>
          <Point WireName="4:E3_e3" Position="592.803 321.554 0"/>
          <Point WireName="5:F3_j3" Position="394.718 311.196 0"/>
          <Point WireName="6:K3_k3" Position="210.969 301.008 0"/>
          <Point WireName="7:E4_e4" Position="588.953 386.289 0"/>
          <Point WireName="8:J4_f4" Position="395.505 377.507 0"/>
          <Point WireName="9:K4_k4" Position="206.793 367.997 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="441.121 243.7 0 1" PositionInProbeFrame="29.9841 11.9345 -2.12179 1"/>
          <MiddleWire PositionInImageFrame="394.718 311.196 0 1" PositionInProbeFrame="34.7453 15.8904 -2.39585 1"/>
          <MiddleWire PositionInImageFrame="395.505 377.507 0 1" PositionInProbeFrame="39.8666 15.9271 -1.32833 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.08788"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.50969"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.19789"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.5841 -2.54489"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="0.143098 -4.24017"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-2.942 -5.81419"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-3.17193 -3.99311"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-12.4282 -4.59646"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-1.46108 -4.7252"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-4.59228 -8.7319"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="3.29865 -7.11313"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-3.20804 -7.21037"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="429.854" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="429.854429"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="58" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="589.837 253.043 0"/>
          <Point WireName="2:I2_f2" Position="440.013 244.215 0"/>
          <Point WireName="3:J2_j2" Position="274.703 233.773 0"/>
          <Point WireName="4:E3_e3" Position="590.225 321.512 0"/>
          <Point WireName="5:F3_j3" Position="391.284 311.579 0"/>
          <Point WireName="6:K3_k3" Position="210.051 300.786 0"/>
          <Point WireName="7:E4_e4" Position="585.677 387.165 0"/>
          <Point WireName="8:J4_f4" Position="394.41 377.935 0"/>
          <Point WireName="9:K4_k4" Position="205.577 367.978 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="440.013 244.215 0 1" PositionInProbeFrame="29.735 11.8544 -1.95344 1"/>
          <MiddleWire PositionInImageFrame="391.284 311.579 0 1" PositionInProbeFrame="34.4722 15.9721 -2.38723 1"/>
          <MiddleWire PositionInImageFrame="394.41 377.935 0 1" PositionInProbeFrame="39.6142 15.7927 -1.21244 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.996967"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.51664"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.10836"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-9.12639 0.712397"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-2.96433 -0.091195"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-4.63472 -2.11504"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-6.321 -0.273923"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-14.3666 -0.386206"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-2.94305 -1.26859"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-8.45158 -4.07642"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-0.375064 -3.05135"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-4.99946 -3.53208"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="429.933" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="429.932657"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="59" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="589.291 253.324 0"/>
          <Point WireName="2:I2_f2" Position="439.677 244.385 0"/>
          <Point WireName="3:J2_j2" Position="274.653 234.161 0"/>
          <Point WireName="4:E3_e3" Position="589.541 321.206 0"/>
          <Point WireName="5:F3_j3" Position="389.64 311.603 0"/>
          <Point WireName="6:K3_k3" Position="209.495 300.082 0"/>
          <Point WireName="7:E4_e4" Position="584.266 387.045 0"/>
          <Point WireName="8:J4_f4" Position="394.544 378.071 0"/>
          <Point WireName="9:K4_k4" Position="204.93 367.962 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="439.677 244.385 0 1" PositionInProbeFrame="29.7938 11.8497 -1.79293 1"/>
          <MiddleWire PositionInImageFrame="389.64 311.603 0 1" PositionInProbeFrame="34.5128 16.0314 -2.39048 1"/>
          <MiddleWire PositionInImageFrame="394.544 378.071 0 1" PositionInProbeFrame="39.663 15.6796 -1.22729 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.895324"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.52595"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.18629"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-9.93445 0.388016"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-4.24685 -0.577253"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-4.94304 -2.36333"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-7.27193 -1.1724"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-15.2834 -0.922672"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-3.76259 -2.60188"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-10.1336 -4.77591"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-1.47924 -3.56377"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-5.91381 -4.16334"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="430.01" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="430.010229"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="60" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="589.394 252.699 0"/>
          <Point WireName="2:I2_f2" Position="440.391 243.723 0"/>
          <Point WireName="3:J2_j2" Position="274.648 233.157 0"/>
          <Point WireName="4:E3_e3" Position="589.474 320.282 0"/>
          <Point WireName="5:F3_j3" Position="388.41 310.46 0"/>
          <Point WireName="6:K3_k3" Position="210.244 298.386 0"/>
          <Point WireName="7:E4_e4" Position="584.373 386.028 0"/>
          <Point WireName="8:J4_f4" Position="395.944 376.892 0"/>
          <Point WireName="9:K4_k4" Position="206.645 365.922 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="440.391 243.723 0 1" PositionInProbeFrame="29.806 11.8502 -1.6783 1"/>
          <MiddleWire PositionInImageFrame="388.41 310.46 0 1" PositionInProbeFrame="34.5054 16.2006 -2.39118 1"/>
          <MiddleWire PositionInImageFrame="395.944 376.892 0 1" PositionInProbeFrame="39.6793 15.6962 -1.04538 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.777745"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.47868"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.995459"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-9.25124 -0.200141"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-4.16804 -1.29874"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-4.36748 -3.40201"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-6.7684 -2.04921"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-14.2216 -1.97343"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-2.44192 -4.33639"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-9.46513 -5.73488"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-1.17348 -4.81353"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-3.63774 -6.23183"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="430.089" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="430.089329"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="61" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="590.846 250.729 0"/>
          <Point WireName="2:I2_f2" Position="441.159 242.746 0"/>
          <Point WireName="3:J2_j2" Position="274.801 233.005 0"/>
          <Point WireName="4:E3_e3" Position="590.249 318.357 0"/>
          <Point WireName="5:F3_j3" Position="388.071 309.366 0"/>
          <Point WireName="6:K3_k3" Position="210.482 297.7 0"/>
          <Point WireName="7:E4_e4" Position="585.443 384.014 0"/>
          <Point WireName="8:J4_f4" Position="396.919 376 0"/>
          <Point WireName="9:K4_k4" Position="207.033 365.495 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="441.159 242.746 0 1" PositionInProbeFrame="29.8974 11.9082 -1.54077 1"/>
          <MiddleWire PositionInImageFrame="388.071 309.366 0 1" PositionInProbeFrame="34.5812 16.3088 -2.39826 1"/>
          <MiddleWire PositionInImageFrame="396.919 376 0 1" PositionInProbeFrame="39.7674 15.7261 -0.955122 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.635516"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.4568"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.932734"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-7.2793 -3.29615"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-3.43992 -3.42522"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-3.69379 -4.66912"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-5.47049 -5.09289"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-13.2393 -4.13817"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-1.68122 -6.12811"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-7.87036 -8.85979"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-0.445048 -6.85053"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-2.72348 -7.7578"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="430.167" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="430.167186"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="62" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="591.531 250.056 0"/>
          <Point WireName="2:I2_f2" Position="442.724 240.954 0"/>
          <Point WireName="3:J2_j2" Position="275.305 230.899 0"/>
          <Point WireName="4:E3_e3" Position="590.831 317.553 0"/>
          <Point WireName="5:F3_j3" Position="388.727 307.046 0"/>
          <Point WireName="6:K3_k3" Position="211.737 295.904 0"/>
          <Point WireName="7:E4_e4" Position="585.738 382.834 0"/>
          <Point WireName="8:J4_f4" Position="399.429 373.963 0"/>
          <Point WireName="9:K4_k4" Position="208.081 364.133 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="442.724 240.954 0 1" PositionInProbeFrame="29.7759 11.8032 -1.73198 1"/>
          <MiddleWire PositionInImageFrame="388.727 307.046 0 1" PositionInProbeFrame="34.4645 16.3139 -2.45078 1"/>
          <MiddleWire PositionInImageFrame="399.429 373.963 0 1" PositionInProbeFrame="39.6431 15.5468 -1.22889 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.750742"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.4835"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.14739"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.77057 -2.43922"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-2.11626 -3.68343"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-3.36781 -5.23011"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-5.05971 -4.36443"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-12.6642 -4.9126"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-0.600031 -6.37444"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-7.74094 -8.50624"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="1.80614 -7.34869"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-1.84428 -7.56746"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="430.246" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="430.245957"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="63" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="592.154 249.152 0"/>
          <Point WireName="2:I2_f2" Position="443.508 240.148 0"/>
          <Point WireName="3:J2_j2" Position="276.217 230.145 0"/>
          <Point WireName="4:E3_e3" Position="591.554 316.581 0"/>
          <Point WireName="5:F3_j3" Position="389.018 306.471 0"/>
          <Point WireName="6:K3_k3" Position="212.756 295.187 0"/>
          <Point WireName="7:E4_e4" Position="586.712 381.592 0"/>
          <Point WireName="8:J4_f4" Position="400.36 373.453 0"/>
          <Point WireName="9:K4_k4" Position="209.121 363.842 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="443.508 240.148 0 1" PositionInProbeFrame="29.7688 11.8282 -1.62472 1"/>
          <MiddleWire PositionInImageFrame="389.018 306.471 0 1" PositionInProbeFrame="34.4472 16.3808 -2.43113 1"/>
          <MiddleWire PositionInImageFrame="400.36 373.453 0 1" PositionInProbeFrame="39.6366 15.5808 -1.10499 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.640943"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.44882"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.02478"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-5.89206 -3.13473"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-1.63067 -4.30074"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-2.20165 -5.75885"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-4.0774 -5.12579"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-11.3371 -5.22659"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="0.67714 -6.86024"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-6.50463 -9.53503"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="2.25707 -7.67355"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-0.542857 -7.62523"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="430.324" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="430.323757"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="64" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="592.182 248.513 0"/>
          <Point WireName="2:I2_f2" Position="443.623 239.498 0"/>
          <Point WireName="3:J2_j2" Position="275.694 229.089 0"/>
          <Point WireName="4:E3_e3" Position="592.216 315.854 0"/>
          <Point WireName="5:F3_j3" Position="388.477 305.448 0"/>
          <Point WireName="6:K3_k3" Position="212.269 294.229 0"/>
          <Point WireName="7:E4_e4" Position="586.772 380.757 0"/>
          <Point WireName="8:J4_f4" Position="400.679 372.812 0"/>
          <Point WireName="9:K4_k4" Position="208.425 362.887 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="443.623 239.498 0 1" PositionInProbeFrame="29.7634 11.7984 -1.69461 1"/>
          <MiddleWire PositionInImageFrame="388.477 305.448 0 1" PositionInProbeFrame="34.4346 16.4252 -2.52386 1"/>
          <MiddleWire PositionInImageFrame="400.679 372.812 0 1" PositionInProbeFrame="39.6298 15.5282 -1.19768 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.716401"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.53527"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.12489"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-5.819 -3.7722"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-1.48838 -4.92869"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-2.68263 -6.76728"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-3.3607 -5.84764"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-11.7941 -6.21455"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="0.241653 -7.7576"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-6.37993 -10.3606"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="2.60106 -8.27904"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-1.17748 -8.51637"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="430.402" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="430.401529"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="65" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="592.013 248.355 0"/>
          <Point WireName="2:I2_f2" Position="444.649 239.199 0"/>
          <Point WireName="3:J2_j2" Position="275.247 229.29 0"/>
          <Point WireName="4:E3_e3" Position="592.018 315.91 0"/>
          <Point WireName="5:F3_j3" Position="387.827 305.543 0"/>
          <Point WireName="6:K3_k3" Position="211.958 294.197 0"/>
          <Point WireName="7:E4_e4" Position="587.063 380.233 0"/>
          <Point WireName="8:J4_f4" Position="401.687 372.885 0"/>
          <Point WireName="9:K4_k4" Position="207.495 362.627 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="444.649 239.199 0 1" PositionInProbeFrame="29.7814 11.9549 -1.54795 1"/>
          <MiddleWire PositionInImageFrame="387.827 305.543 0 1" PositionInProbeFrame="34.4517 16.7389 -2.16872 1"/>
          <MiddleWire PositionInImageFrame="401.687 372.885 0 1" PositionInProbeFrame="39.6445 15.7069 -0.975681 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.543615"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.17339"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.903496"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-2.79896 -4.27192"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="0.632445 -5.36942"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="0.028622 -6.25845"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-0.239991 -6.10468"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-6.1866 -5.87867"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.21296 -7.32379"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-2.64068 -11.1698"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="4.18453 -8.24712"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="1.30391 -8.28186"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="430.481" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="430.480786"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="66" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="591.974 248.301 0"/>
          <Point WireName="2:I2_f2" Position="445.185 239.236 0"/>
          <Point WireName="3:J2_j2" Position="275.52 229.643 0"/>
          <Point WireName="4:E3_e3" Position="592.116 316.41 0"/>
          <Point WireName="5:F3_j3" Position="385.522 305.595 0"/>
          <Point WireName="6:K3_k3" Position="212.011 293.998 0"/>
          <Point WireName="7:E4_e4" Position="586.743 380.077 0"/>
          <Point WireName="8:J4_f4" Position="402.495 372.896 0"/>
          <Point WireName="9:K4_k4" Position="207.34 361.699 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="445.185 239.236 0 1" PositionInProbeFrame="29.7682 11.9368 -1.12623 1"/>
          <MiddleWire PositionInImageFrame="385.522 305.595 0 1" PositionInProbeFrame="34.3978 16.9248 -2.03544 1"/>
          <MiddleWire PositionInImageFrame="402.495 372.896 0 1" PositionInProbeFrame="39.6253 15.6392 -0.616896 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.368429"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.01233"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.650289"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-3.01447 -3.76691"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-1.42905 -4.78538"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="0.133544 -5.09287"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-0.282807 -5.02886"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-5.17022 -4.9055"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.135 -6.6429"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-3.06658 -10.7323"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="1.58567 -7.66999"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="1.05286 -8.31314"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="430.559" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="430.558514"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="67" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="592.557 247.816 0"/>
          <Point WireName="2:I2_f2" Position="447.95 238.181 0"/>
          <Point WireName="3:J2_j2" Position="276.326 229.264 0"/>
          <Point WireName="4:E3_e3" Position="592.856 316.021 0"/>
          <Point WireName="5:F3_j3" Position="384.787 304.396 0"/>
          <Point WireName="6:K3_k3" Position="211.984 293.282 0"/>
          <Point WireName="7:E4_e4" Position="588.434 379.525 0"/>
          <Point WireName="8:J4_f4" Position="404.809 371.858 0"/>
          <Point WireName="9:K4_k4" Position="207.33 360.923 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="447.95 238.181 0 1" PositionInProbeFrame="29.6311 11.7492 -1.4466 1"/>
          <MiddleWire PositionInImageFrame="384.787 304.396 0 1" PositionInProbeFrame="34.2641 16.9997 -2.11729 1"/>
          <MiddleWire PositionInImageFrame="404.809 371.858 0 1" PositionInProbeFrame="39.5012 15.5122 -0.740102 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.418787"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.06612"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.687772"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-2.44169 -2.53661"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="0.801594 -4.17295"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="0.931513 -3.79899"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="0.438349 -3.70553"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-5.19531 -4.37853"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.09157 -5.69604"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-1.40164 -9.57489"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="3.19027 -7.05947"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="1.01918 -7.42871"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="430.636" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="430.635971"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="68" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="592.87 247.689 0"/>
          <Point WireName="2:I2_f2" Position="449.83 237.138 0"/>
          <Point WireName="3:J2_j2" Position="277.519 227.806 0"/>
          <Point WireName="4:E3_e3" Position="593.118 314.871 0"/>
          <Point WireName="5:F3_j3" Position="383.98 302.356 0"/>
          <Point WireName="6:K3_k3" Position="212.693 292.479 0"/>
          <Point WireName="7:E4_e4" Position="589.522 378.551 0"/>
          <Point WireName="8:J4_f4" Position="407.492 370.107 0"/>
          <Point WireName="9:K4_k4" Position="208.208 359.686 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="449.83 237.138 0 1" PositionInProbeFrame="29.6142 11.6501 -1.58875 1"/>
          <MiddleWire PositionInImageFrame="383.98 302.356 0 1" PositionInProbeFrame="34.2368 17.0973 -2.25367 1"/>
          <MiddleWire PositionInImageFrame="407.492 370.107 0 1" PositionInProbeFrame="39.4871 15.3671 -0.908668 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.561678"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.20475"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.889022"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-2.11325 -2.45627"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="2.26424 -5.08254"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="2.13906 -5.15857"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="0.698004 -4.65732"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-5.43049 -6.25905"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.79676 -6.43144"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-0.334856 -10.3605"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="5.32489 -8.71507"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="1.87564 -8.60823"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="430.715" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="430.714686"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="69" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="593.168 247.428 0"/>
          <Point WireName="2:I2_f2" Position="451.207 237.333 0"/>
          <Point WireName="3:J2_j2" Position="278.151 226.245 0"/>
          <Point WireName="4:E3_e3" Position="593.385 313.452 0"/>
          <Point WireName="5:F3_j3" Position="382.982 302.028 0"/>
          <Point WireName="6:K3_k3" Position="214.083 291.251 0"/>
          <Point WireName="7:E4_e4" Position="590.102 377.861 0"/>
          <Point WireName="8:J4_f4" Position="408.706 370.117 0"/>
          <Point WireName="9:K4_k4" Position="209.347 358.411 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="451.207 237.333 0 1" PositionInProbeFrame="29.471 11.5615 -1.71608 1"/>
          <MiddleWire PositionInImageFrame="382.982 302.028 0 1" PositionInProbeFrame="34.0746 17.2219 -2.48018 1"/>
          <MiddleWire PositionInImageFrame="408.706 370.117 0 1" PositionInProbeFrame="39.3546 15.3303 -0.903806 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.61415"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.39114"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.813546"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-1.76384 -0.728377"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="3.24112 -3.00469"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="2.81749 -4.90824"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="0.991725 -4.09976"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-5.82693 -4.6921"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="5.20673 -5.89671"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="0.246434 -9.08642"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="6.0071 -6.87272"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="3.00871 -8.13118"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="430.792" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="430.792357"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="70" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="593.628 246.08 0"/>
          <Point WireName="2:I2_f2" Position="451.334 237.089 0"/>
          <Point WireName="3:J2_j2" Position="277.524 226.463 0"/>
          <Point WireName="4:E3_e3" Position="593.964 311.511 0"/>
          <Point WireName="5:F3_j3" Position="381.687 302.004 0"/>
          <Point WireName="6:K3_k3" Position="213.151 291.554 0"/>
          <Point WireName="7:E4_e4" Position="590.958 376.575 0"/>
          <Point WireName="8:J4_f4" Position="408.415 370.182 0"/>
          <Point WireName="9:K4_k4" Position="208.473 358.456 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="451.334 237.089 0 1" PositionInProbeFrame="29.4525 11.5569 -1.64866 1"/>
          <MiddleWire PositionInImageFrame="381.687 302.004 0 1" PositionInProbeFrame="34.0401 17.3018 -2.54284 1"/>
          <MiddleWire PositionInImageFrame="408.415 370.182 0 1" PositionInProbeFrame="39.3409 15.3699 -0.759381 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.548589"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.43536"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.689336"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-1.2224 -1.73429"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="2.93115 -2.93763"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="2.26499 -4.35718"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.65489 -5.70551"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-6.35155 -4.35128"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="4.35129 -5.26974"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="1.18972 -10.044"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="5.15673 -6.51987"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="2.2132 -7.7709"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="430.87" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="430.870200"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="71" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="592.807 246.198 0"/>
          <Point WireName="2:I2_f2" Position="451.007 237.159 0"/>
          <Point WireName="3:J2_j2" Position="276.74 225.862 0"/>
          <Point WireName="4:E3_e3" Position="593.276 311.607 0"/>
          <Point WireName="5:F3_j3" Position="380.114 302.011 0"/>
          <Point WireName="6:K3_k3" Position="211.933 291.679 0"/>
          <Point WireName="7:E4_e4" Position="590.15 376.885 0"/>
          <Point WireName="8:J4_f4" Position="407.795 370.351 0"/>
          <Point WireName="9:K4_k4" Position="207.339 358.497 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="451.007 237.159 0 1" PositionInProbeFrame="29.4274 11.5376 -1.55407 1"/>
          <MiddleWire PositionInImageFrame="380.114 302.011 0 1" PositionInProbeFrame="34.008 17.3694 -2.44738 1"/>
          <MiddleWire PositionInImageFrame="407.795 370.351 0 1" PositionInProbeFrame="39.318 15.3695 -0.620219 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.44998"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.31928"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.557215"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-1.85751 -1.17543"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="1.83213 -2.43474"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="1.65472 -4.42349"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.17553 -5.17205"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-6.41494 -3.77609"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.32849 -4.59405"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="0.613974 -9.29955"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="3.52539 -5.92623"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="1.29814 -7.18136"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="430.948" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="430.947886"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="72" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="591.893 246.506 0"/>
          <Point WireName="2:I2_f2" Position="452.07 237.158 0"/>
          <Point WireName="3:J2_j2" Position="276.701 224.583 0"/>
          <Point WireName="4:E3_e3" Position="592.769 311.166 0"/>
          <Point WireName="5:F3_j3" Position="379.313 302.05 0"/>
          <Point WireName="6:K3_k3" Position="212.56 291.07 0"/>
          <Point WireName="7:E4_e4" Position="589.456 377.196 0"/>
          <Point WireName="8:J4_f4" Position="408.853 370.381 0"/>
          <Point WireName="9:K4_k4" Position="208.126 357.912 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="452.07 237.158 0 1" PositionInProbeFrame="29.4081 11.3722 -1.62879 1"/>
          <MiddleWire PositionInImageFrame="379.313 302.05 0 1" PositionInProbeFrame="33.9905 17.4159 -2.33893 1"/>
          <MiddleWire PositionInImageFrame="408.853 370.381 0 1" PositionInProbeFrame="39.3084 15.2623 -0.521462 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.537798"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.20207"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.488107"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-3.17299 -0.561141"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="1.29156 -2.19295"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="1.20671 -5.39425"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="0.275727 -5.29812"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-5.93676 -3.33059"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.55268 -4.88565"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-0.464282 -8.66465"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="2.57823 -5.65833"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="1.69113 -7.44053"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="431.026" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="431.025971"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="73" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="592.848 245.728 0"/>
          <Point WireName="2:I2_f2" Position="455.175 235.926 0"/>
          <Point WireName="3:J2_j2" Position="278.633 224.447 0"/>
          <Point WireName="4:E3_e3" Position="594.011 309.983 0"/>
          <Point WireName="5:F3_j3" Position="379.653 301.554 0"/>
          <Point WireName="6:K3_k3" Position="212.966 291.066 0"/>
          <Point WireName="7:E4_e4" Position="590.913 376.163 0"/>
          <Point WireName="8:J4_f4" Position="412.488 369.623 0"/>
          <Point WireName="9:K4_k4" Position="209.368 357.803 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="455.175 235.926 0 1" PositionInProbeFrame="29.3995 11.162 -1.74209 1"/>
          <MiddleWire PositionInImageFrame="379.653 301.554 0 1" PositionInProbeFrame="33.9934 17.3912 -2.18119 1"/>
          <MiddleWire PositionInImageFrame="412.488 369.623 0 1" PositionInProbeFrame="39.3027 15.0047 -0.633558 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.673429"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.04886"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.611203"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-3.10879 -1.18972"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="2.46138 -3.35277"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="2.24931 -5.42879"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="0.618595 -6.3283"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-5.03056 -3.62746"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.06099 -4.79376"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="0.085544 -9.54124"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="3.90885 -6.36263"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="2.02827 -7.45004"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="431.104" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="431.104271"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="74" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="593.711 244.585 0"/>
          <Point WireName="2:I2_f2" Position="457.842 235.061 0"/>
          <Point WireName="3:J2_j2" Position="279.652 223.988 0"/>
          <Point WireName="4:E3_e3" Position="595.493 308.906 0"/>
          <Point WireName="5:F3_j3" Position="379.655 300.313 0"/>
          <Point WireName="6:K3_k3" Position="213.752 290.254 0"/>
          <Point WireName="7:E4_e4" Position="591.799 375.819 0"/>
          <Point WireName="8:J4_f4" Position="414.865 368.666 0"/>
          <Point WireName="9:K4_k4" Position="210.178 356.915 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="457.842 235.061 0 1" PositionInProbeFrame="29.2615 11.0276 -1.88189 1"/>
          <MiddleWire PositionInImageFrame="379.655 300.313 0 1" PositionInProbeFrame="33.8552 17.4938 -2.14477 1"/>
          <MiddleWire PositionInImageFrame="414.865 368.666 0 1" PositionInProbeFrame="39.1732 14.8987 -0.644961 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.799395"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.00927"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.597807"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-2.01814 -0.444373"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="4.24086 -2.39756"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="3.49009 -4.01939"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="2.33083 -5.51211"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-3.25543 -2.90635"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="4.07083 -3.73805"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="1.20372 -7.98898"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="5.03043 -5.51309"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="3.06358 -6.46602"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="431.182" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="431.182043"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="75" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="594.734 244.48 0"/>
          <Point WireName="2:I2_f2" Position="458.421 235.749 0"/>
          <Point WireName="3:J2_j2" Position="279.382 224.06 0"/>
          <Point WireName="4:E3_e3" Position="595.842 309.117 0"/>
          <Point WireName="5:F3_j3" Position="379.114 300.197 0"/>
          <Point WireName="6:K3_k3" Position="214.674 288.947 0"/>
          <Point WireName="7:E4_e4" Position="591.897 376.189 0"/>
          <Point WireName="8:J4_f4" Position="416.037 368.975 0"/>
          <Point WireName="9:K4_k4" Position="210.692 355.457 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="458.421 235.749 0 1" PositionInProbeFrame="29.2712 10.9306 -1.78928 1"/>
          <MiddleWire PositionInImageFrame="379.114 300.197 0 1" PositionInProbeFrame="33.8456 17.4913 -2.21065 1"/>
          <MiddleWire PositionInImageFrame="416.037 368.975 0 1" PositionInProbeFrame="39.1785 14.7349 -0.659729 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.717131"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.06121"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.595595"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-2.15263 -0.561052"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="3.1141 -1.74454"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="2.06088 -3.94609"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.52516 -5.31588"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-4.19354 -2.98734"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.83612 -5.04307"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="0.149918 -7.63461"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="4.33416 -5.25074"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="2.42362 -7.92476"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="431.26" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="431.259829"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="76" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="596.229 243.991 0"/>
          <Point WireName="2:I2_f2" Position="458.926 235.897 0"/>
          <Point WireName="3:J2_j2" Position="278.6 224.419 0"/>
          <Point WireName="4:E3_e3" Position="595.614 309.254 0"/>
          <Point WireName="5:F3_j3" Position="377.129 300.504 0"/>
          <Point WireName="6:K3_k3" Position="216.48 288.93 0"/>
          <Point WireName="7:E4_e4" Position="591.477 376.194 0"/>
          <Point WireName="8:J4_f4" Position="417.483 369.299 0"/>
          <Point WireName="9:K4_k4" Position="211.559 355.742 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="458.926 235.897 0 1" PositionInProbeFrame="29.2638 10.9453 -1.76344 1"/>
          <MiddleWire PositionInImageFrame="377.129 300.504 0 1" PositionInProbeFrame="33.7848 17.7022 -2.65413 1"/>
          <MiddleWire PositionInImageFrame="417.483 369.299 0 1" PositionInProbeFrame="39.1617 14.6374 -0.827667 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.691657"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.48893"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.732699"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-0.482666 -0.961705"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="3.64876 -1.47606"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="1.45348 -3.40834"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.48579 -5.0932"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-5.79022 -2.52441"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="5.82994 -4.86692"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-0.0672929 -7.5477"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="5.80306 -4.80404"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="3.49299 -7.44904"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="431.339" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="431.339229"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="77" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="596.716 243.801 0"/>
          <Point WireName="2:I2_f2" Position="459.629 235.28 0"/>
          <Point WireName="3:J2_j2" Position="278.246 223.938 0"/>
          <Point WireName="4:E3_e3" Position="595.567 309.866 0"/>
          <Point WireName="5:F3_j3" Position="376.554 300.394 0"/>
          <Point WireName="6:K3_k3" Position="216.169 288.56 0"/>
          <Point WireName="7:E4_e4" Position="592.049 376.061 0"/>
          <Point WireName="8:J4_f4" Position="418.134 369.049 0"/>
          <Point WireName="9:K4_k4" Position="211.076 355.669 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="459.629 235.28 0 1" PositionInProbeFrame="29.2559 10.9219 -1.8074 1"/>
          <MiddleWire PositionInImageFrame="376.554 300.394 0 1" PositionInProbeFrame="33.7727 17.7586 -2.64688 1"/>
          <MiddleWire PositionInImageFrame="418.134 369.049 0 1" PositionInProbeFrame="39.1545 14.6217 -0.844005 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.739516"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.47729"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.758924"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="0.31577 -1.13762"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="4.31363 -2.0164"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="1.40163 -3.69235"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.78509 -4.46716"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-5.54703 -2.47321"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="5.85462 -5.00306"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="0.885826 -7.6661"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="6.37978 -4.96075"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="3.38026 -7.28903"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="431.417" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="431.417071"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="78" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="596.056 244.021 0"/>
          <Point WireName="2:I2_f2" Position="460.251 235.019 0"/>
          <Point WireName="3:J2_j2" Position="278.598 223.297 0"/>
          <Point WireName="4:E3_e3" Position="595.133 310.47 0"/>
          <Point WireName="5:F3_j3" Position="376.604 300.255 0"/>
          <Point WireName="6:K3_k3" Position="217.045 287.657 0"/>
          <Point WireName="7:E4_e4" Position="592.075 376.236 0"/>
          <Point WireName="8:J4_f4" Position="419.005 368.864 0"/>
          <Point WireName="9:K4_k4" Position="211.713 354.711 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="460.251 235.019 0 1" PositionInProbeFrame="29.243 10.9065 -1.73144 1"/>
          <MiddleWire PositionInImageFrame="376.604 300.255 0 1" PositionInProbeFrame="33.7621 17.8402 -2.4421 1"/>
          <MiddleWire PositionInImageFrame="419.005 368.864 0 1" PositionInProbeFrame="39.1456 14.6359 -0.68556 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.669505"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.29093"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.647287"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="0.238445 -0.655033"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="4.3145 -2.02929"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="2.33161 -3.95465"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.95602 -3.59949"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-3.21495 -2.18017"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="7.33001 -5.50247"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="1.53839 -7.22571"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="6.27843 -4.90244"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="4.63832 -7.84164"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="431.496" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="431.495571"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="79" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="597.043 243.243 0"/>
          <Point WireName="2:I2_f2" Position="462.554 234.282 0"/>
          <Point WireName="3:J2_j2" Position="279.642 223.264 0"/>
          <Point WireName="4:E3_e3" Position="596.055 310.037 0"/>
          <Point WireName="5:F3_j3" Position="377.474 300.289 0"/>
          <Point WireName="6:K3_k3" Position="218.158 287.724 0"/>
          <Point WireName="7:E4_e4" Position="593.042 375.331 0"/>
          <Point WireName="8:J4_f4" Position="421.605 368.494 0"/>
          <Point WireName="9:K4_k4" Position="212.847 354.998 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="462.554 234.282 0 1" PositionInProbeFrame="29.1938 10.7243 -1.71592 1"/>
          <MiddleWire PositionInImageFrame="377.474 300.289 0 1" PositionInProbeFrame="33.724 17.7874 -2.19538 1"/>
          <MiddleWire PositionInImageFrame="421.605 368.494 0 1" PositionInProbeFrame="39.0988 14.4343 -0.642538 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.667208"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.06417"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.616395"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="0.19009 -0.612353"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="4.29157 -2.02623"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="2.332 -3.19018"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.84707 -3.20275"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-1.59139 -1.23511"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="7.40106 -4.63471"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="1.47903 -7.29301"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="6.11821 -4.54199"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="4.73608 -6.74527"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="431.573" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="431.573029"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="80" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="597.732 243.002 0"/>
          <Point WireName="2:I2_f2" Position="463.472 233.417 0"/>
          <Point WireName="3:J2_j2" Position="280.452 222.436 0"/>
          <Point WireName="4:E3_e3" Position="596.916 309.86 0"/>
          <Point WireName="5:F3_j3" Position="377.912 299.882 0"/>
          <Point WireName="6:K3_k3" Position="219.173 286.786 0"/>
          <Point WireName="7:E4_e4" Position="593.537 374.985 0"/>
          <Point WireName="8:J4_f4" Position="423.225 367.915 0"/>
          <Point WireName="9:K4_k4" Position="213.709 354.252 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="463.472 233.417 0 1" PositionInProbeFrame="29.1501 10.6389 -1.53777 1"/>
          <MiddleWire PositionInImageFrame="377.912 299.882 0 1" PositionInProbeFrame="33.6717 17.7503 -2.06689 1"/>
          <MiddleWire PositionInImageFrame="423.225 367.915 0 1" PositionInProbeFrame="39.0492 14.2789 -0.576037 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.495704"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.942215"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.555837"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-0.203147 -0.0482252"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="3.14579 -2.11554"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="2.05439 -3.15667"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.64017 -2.56842"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-0.852373 -0.718047"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="7.34226 -4.69355"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="0.9211 -6.82261"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="5.36215 -4.34453"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="4.5373 -6.60613"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="431.651" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="431.651057"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="81" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="598.227 242.023 0"/>
          <Point WireName="2:I2_f2" Position="464.664 232.986 0"/>
          <Point WireName="3:J2_j2" Position="280.149 222.447 0"/>
          <Point WireName="4:E3_e3" Position="598.017 309.139 0"/>
          <Point WireName="5:F3_j3" Position="376.313 299.511 0"/>
          <Point WireName="6:K3_k3" Position="218.244 286.519 0"/>
          <Point WireName="7:E4_e4" Position="593.999 373.814 0"/>
          <Point WireName="8:J4_f4" Position="424.022 367.663 0"/>
          <Point WireName="9:K4_k4" Position="212.65 354.081 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="464.664 232.986 0 1" PositionInProbeFrame="29.1464 10.5355 -1.5552 1"/>
          <MiddleWire PositionInImageFrame="376.313 299.511 0 1" PositionInProbeFrame="33.6484 17.8488 -2.11734 1"/>
          <MiddleWire PositionInImageFrame="424.022 367.663 0 1" PositionInProbeFrame="39.0475 14.186 -0.532663 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.524878"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.96546"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.525067"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="0.0388396 -0.984758"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="3.1693 -2.48076"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="1.49284 -2.93357"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="2.51911 -3.23925"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-1.38259 -0.852048"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="6.1847 -4.70752"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="1.19159 -7.93442"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="4.72333 -4.51418"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="3.28118 -6.51576"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="431.73" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="431.730414"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="82" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="597.789 241.365 0"/>
          <Point WireName="2:I2_f2" Position="466.691 231.885 0"/>
          <Point WireName="3:J2_j2" Position="280.73 221.318 0"/>
          <Point WireName="4:E3_e3" Position="597.848 308.89 0"/>
          <Point WireName="5:F3_j3" Position="375.397 297.633 0"/>
          <Point WireName="6:K3_k3" Position="217.393 285.528 0"/>
          <Point WireName="7:E4_e4" Position="593.296 373.602 0"/>
          <Point WireName="8:J4_f4" Position="426.437 366.52 0"/>
          <Point WireName="9:K4_k4" Position="212.134 353.763 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="466.691 231.885 0 1" PositionInProbeFrame="29.1286 10.3491 -1.72716 1"/>
          <MiddleWire PositionInImageFrame="375.397 297.633 0 1" PositionInProbeFrame="33.6433 17.8792 -1.93887 1"/>
          <MiddleWire PositionInImageFrame="426.437 366.52 0 1" PositionInProbeFrame="39.0298 13.9213 -0.739289 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.713002"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.765176"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.724777"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-0.58938 -1.45275"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="3.88228 -3.42811"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="1.88542 -3.81229"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="2.17022 -3.28656"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-0.868898 -2.39783"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="5.15595 -5.4235"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="0.318485 -7.93302"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="5.42195 -5.49573"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="2.59756 -6.54711"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="431.808" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="431.808429"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="83" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="598.002 241.062 0"/>
          <Point WireName="2:I2_f2" Position="468.144 231.781 0"/>
          <Point WireName="3:J2_j2" Position="279.96 221.114 0"/>
          <Point WireName="4:E3_e3" Position="597.757 308.303 0"/>
          <Point WireName="5:F3_j3" Position="371.842 296.537 0"/>
          <Point WireName="6:K3_k3" Position="216.483 284.914 0"/>
          <Point WireName="7:E4_e4" Position="592.689 373.11 0"/>
          <Point WireName="8:J4_f4" Position="428.052 366.416 0"/>
          <Point WireName="9:K4_k4" Position="212.276 352.761 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="468.144 231.781 0 1" PositionInProbeFrame="29.1113 10.2175 -1.97921 1"/>
          <MiddleWire PositionInImageFrame="371.842 296.537 0 1" PositionInProbeFrame="33.5881 18.1038 -2.33851 1"/>
          <MiddleWire PositionInImageFrame="428.052 366.416 0 1" PositionInProbeFrame="39.0159 13.7741 -0.942284 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.966076"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.10118"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.912575"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-0.160291 -1.69891"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="5.1436 -3.46172"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="1.33033 -3.87436"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="2.31061 -3.80951"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-3.60471 -3.33863"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="4.47561 -5.87081"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-0.041789 -8.3548"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="6.71369 -5.51486"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="2.98454 -7.37575"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="431.886" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="431.886186"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="84" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="597.583 239.768 0"/>
          <Point WireName="2:I2_f2" Position="469.153 230.997 0"/>
          <Point WireName="3:J2_j2" Position="280.024 220.443 0"/>
          <Point WireName="4:E3_e3" Position="598.04 306.815 0"/>
          <Point WireName="5:F3_j3" Position="369.467 296.756 0"/>
          <Point WireName="6:K3_k3" Position="214.731 284.009 0"/>
          <Point WireName="7:E4_e4" Position="593.657 371.979 0"/>
          <Point WireName="8:J4_f4" Position="429.82 365.948 0"/>
          <Point WireName="9:K4_k4" Position="211.171 352.733 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="469.153 230.997 0 1" PositionInProbeFrame="28.9734 10.1331 -2.02596 1"/>
          <MiddleWire PositionInImageFrame="369.467 296.756 0 1" PositionInProbeFrame="33.4379 18.2289 -2.35363 1"/>
          <MiddleWire PositionInImageFrame="429.82 365.948 0 1" PositionInProbeFrame="38.879 13.6562 -0.985454 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.00073"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.08158"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.93012"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-0.306598 -1.04778"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="5.34797 -2.35155"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="1.66357 -2.57823"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="2.8737 -3.34377"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-4.18643 -1.06587"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.00018 -4.79573"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="1.21355 -7.52179"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="7.30551 -4.08978"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="2.16278 -5.41438"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="431.967" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="431.966686"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="85" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="594.359 239.542 0"/>
          <Point WireName="2:I2_f2" Position="467.764 230.589 0"/>
          <Point WireName="3:J2_j2" Position="278.878 220.223 0"/>
          <Point WireName="4:E3_e3" Position="595.757 306.741 0"/>
          <Point WireName="5:F3_j3" Position="366.07 296.751 0"/>
          <Point WireName="6:K3_k3" Position="212.662 284.527 0"/>
          <Point WireName="7:E4_e4" Position="591.217 372.119 0"/>
          <Point WireName="8:J4_f4" Position="428.562 365.641 0"/>
          <Point WireName="9:K4_k4" Position="208.98 353.651 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="467.764 230.589 0 1" PositionInProbeFrame="28.9501 9.95621 -2.09873 1"/>
          <MiddleWire PositionInImageFrame="366.07 296.751 0 1" PositionInProbeFrame="33.406 18.2259 -2.43191 1"/>
          <MiddleWire PositionInImageFrame="428.562 365.641 0 1" PositionInProbeFrame="38.8596 13.476 -1.00923 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.10181"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.12934"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.963088"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-4.70586 -0.853617"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="2.2143 -2.44575"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-0.665252 -2.55787"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-0.602771 -2.98751"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-8.01132 -0.723052"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-0.272016 -4.06311"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-2.43791 -6.94183"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="4.04765 -4.09448"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-1.24937 -4.27169"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="432.045" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="432.044743"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="86" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="592.263 240.618 0"/>
          <Point WireName="2:I2_f2" Position="466.633 231.368 0"/>
          <Point WireName="3:J2_j2" Position="275.506 219.378 0"/>
          <Point WireName="4:E3_e3" Position="594.342 307.557 0"/>
          <Point WireName="5:F3_j3" Position="363.837 297.304 0"/>
          <Point WireName="6:K3_k3" Position="211.308 285.88 0"/>
          <Point WireName="7:E4_e4" Position="589.166 373.281 0"/>
          <Point WireName="8:J4_f4" Position="427.644 366.342 0"/>
          <Point WireName="9:K4_k4" Position="207.448 353.108 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="466.633 231.368 0 1" PositionInProbeFrame="28.9395 9.72412 -2.35676 1"/>
          <MiddleWire PositionInImageFrame="363.837 297.304 0 1" PositionInProbeFrame="33.3992 18.1912 -2.53128 1"/>
          <MiddleWire PositionInImageFrame="427.644 366.342 0 1" PositionInProbeFrame="38.8596 13.298 -1.10085 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.4516"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.25619"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.11675"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-7.99423 0.308224"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-0.283767 -1.66834"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-5.23369 -3.50361"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-3.23544 -2.08241"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-11.2524 -0.199739"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-2.84764 -2.84567"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-5.73116 -5.68824"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="1.65418 -3.41372"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-4.02723 -4.94781"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="432.123" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="432.123200"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="87" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="591.452 240.725 0"/>
          <Point WireName="2:I2_f2" Position="466.954 230.833 0"/>
          <Point WireName="3:J2_j2" Position="275.946 219.481 0"/>
          <Point WireName="4:E3_e3" Position="593.188 307.319 0"/>
          <Point WireName="5:F3_j3" Position="361.459 296.165 0"/>
          <Point WireName="6:K3_k3" Position="212.684 284.322 0"/>
          <Point WireName="7:E4_e4" Position="586.598 373.227 0"/>
          <Point WireName="8:J4_f4" Position="428.989 366.303 0"/>
          <Point WireName="9:K4_k4" Position="207.791 352.203 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="466.954 230.833 0 1" PositionInProbeFrame="29.0322 9.71274 -2.24015 1"/>
          <MiddleWire PositionInImageFrame="361.459 296.165 0 1" PositionInProbeFrame="33.4538 18.4152 -2.74174 1"/>
          <MiddleWire PositionInImageFrame="428.989 366.303 0 1" PositionInProbeFrame="38.9422 13.0944 -1.27178 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.35051"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.41578"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.33636"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-8.4927 -0.638783"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-0.72858 -3.38265"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-4.48345 -4.61421"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-4.09645 -3.36995"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-11.8577 -2.41901"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-1.18239 -5.64375"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-8.02698 -6.78707"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="1.82728 -4.65994"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-3.41601 -7.08746"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="432.2" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="432.200129"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="88" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="592.979 240.092 0"/>
          <Point WireName="2:I2_f2" Position="469.624 229.679 0"/>
          <Point WireName="3:J2_j2" Position="276.299 217.342 0"/>
          <Point WireName="4:E3_e3" Position="593.702 307.059 0"/>
          <Point WireName="5:F3_j3" Position="359.313 294.403 0"/>
          <Point WireName="6:K3_k3" Position="213.373 282.477 0"/>
          <Point WireName="7:E4_e4" Position="588.514 372.422 0"/>
          <Point WireName="8:J4_f4" Position="432.501 365.896 0"/>
          <Point WireName="9:K4_k4" Position="208.436 350.461 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="469.624 229.679 0 1" PositionInProbeFrame="28.906 9.50709 -2.19256 1"/>
          <MiddleWire PositionInImageFrame="359.313 294.403 0 1" PositionInProbeFrame="33.2982 18.5436 -2.82237 1"/>
          <MiddleWire PositionInImageFrame="432.501 365.896 0 1" PositionInProbeFrame="38.8183 12.8435 -1.21743 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.31151"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.46649"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.28409"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-7.95684 0.722374"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-0.863028 -2.69246"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-5.13185 -4.8875"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-4.58263 -1.62063"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-12.5082 -2.12791"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-1.50657 -5.63485"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-7.1201 -5.56775"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="1.87702 -3.24222"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-3.79208 -6.96137"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="432.278" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="432.277929"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="89" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="594.163 238.619 0"/>
          <Point WireName="2:I2_f2" Position="472.287 228.616 0"/>
          <Point WireName="3:J2_j2" Position="277.377 217.171 0"/>
          <Point WireName="4:E3_e3" Position="594.575 305.671 0"/>
          <Point WireName="5:F3_j3" Position="356.998 292.558 0"/>
          <Point WireName="6:K3_k3" Position="213.762 282.843 0"/>
          <Point WireName="7:E4_e4" Position="589.312 371.055 0"/>
          <Point WireName="8:J4_f4" Position="437.009 364.957 0"/>
          <Point WireName="9:K4_k4" Position="209.329 350.546 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="472.287 228.616 0 1" PositionInProbeFrame="28.8955 9.3318 -2.25622 1"/>
          <MiddleWire PositionInImageFrame="356.998 292.558 0 1" PositionInProbeFrame="33.2518 18.7087 -3.05772 1"/>
          <MiddleWire PositionInImageFrame="437.009 364.957 0 1" PositionInProbeFrame="38.7992 12.4821 -1.51269 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.37241"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.66476"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.59074"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-7.41267 -0.517235"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="0.0204229 -3.59229"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-4.69849 -4.84721"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-4.34416 -2.7554"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-13.8531 -3.64872"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-1.75748 -5.0417"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-6.95101 -6.66216"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="4.16187 -4.00436"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-3.53473 -6.62915"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="432.355" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="432.355286"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="90" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="595.87 237.615 0"/>
          <Point WireName="2:I2_f2" Position="474.467 228.107 0"/>
          <Point WireName="3:J2_j2" Position="278.324 215.635 0"/>
          <Point WireName="4:E3_e3" Position="594.548 305.831 0"/>
          <Point WireName="5:F3_j3" Position="355.934 290.968 0"/>
          <Point WireName="6:K3_k3" Position="214.561 281.486 0"/>
          <Point WireName="7:E4_e4" Position="590.711 370.389 0"/>
          <Point WireName="8:J4_f4" Position="440.079 364.146 0"/>
          <Point WireName="9:K4_k4" Position="211.016 349.135 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="474.467 228.107 0 1" PositionInProbeFrame="28.9697 9.47857 -2.1847 1"/>
          <MiddleWire PositionInImageFrame="355.934 290.968 0 1" PositionInProbeFrame="33.297 19.0435 -3.07013 1"/>
          <MiddleWire PositionInImageFrame="440.079 364.146 0 1" PositionInProbeFrame="38.8675 12.5757 -1.49634 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.23949"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.63886"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.53405"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-3.10706 -2.56938"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="3.60293 -5.07266"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-1.16626 -7.08076"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-1.70561 -3.61651"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-10.5334 -5.91611"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="1.69216 -7"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-2.81923 -8.32209"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="8.26666 -5.72325"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="0.870351 -8.61451"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="432.433" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="432.432714"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="91" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="596.809 236.237 0"/>
          <Point WireName="2:I2_f2" Position="475.708 227.49 0"/>
          <Point WireName="3:J2_j2" Position="278.748 214.679 0"/>
          <Point WireName="4:E3_e3" Position="595.145 304.325 0"/>
          <Point WireName="5:F3_j3" Position="353.817 290.955 0"/>
          <Point WireName="6:K3_k3" Position="215.442 279.953 0"/>
          <Point WireName="7:E4_e4" Position="591.868 369.396 0"/>
          <Point WireName="8:J4_f4" Position="442.012 363.933 0"/>
          <Point WireName="9:K4_k4" Position="211.306 348.085 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="475.708 227.49 0 1" PositionInProbeFrame="28.9416 9.57248 -2.0566 1"/>
          <MiddleWire PositionInImageFrame="353.817 290.955 0 1" PositionInProbeFrame="33.2174 19.3799 -3.27611 1"/>
          <MiddleWire PositionInImageFrame="442.012 363.933 0 1" PositionInProbeFrame="38.8335 12.628 -1.41685 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.09998"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.81437"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.45104"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-0.540816 -3.53411"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="5.24643 -5.20234"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="0.876653 -7.26847"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="0.583788 -4.68522"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-9.18693 -5.13681"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="4.25498 -7.66862"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="0.0954163 -8.85341"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="10.2266 -5.39037"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="2.90722 -8.77532"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="432.51" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="432.509957"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="92" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="598.528 233.988 0"/>
          <Point WireName="2:I2_f2" Position="480.333 224.893 0"/>
          <Point WireName="3:J2_j2" Position="278.73 214.078 0"/>
          <Point WireName="4:E3_e3" Position="596.026 301.248 0"/>
          <Point WireName="5:F3_j3" Position="353.095 289.895 0"/>
          <Point WireName="6:K3_k3" Position="215.018 279.082 0"/>
          <Point WireName="7:E4_e4" Position="593.919 367.176 0"/>
          <Point WireName="8:J4_f4" Position="445.418 362.454 0"/>
          <Point WireName="9:K4_k4" Position="210.55 346.892 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="480.333 224.893 0 1" PositionInProbeFrame="28.8983 9.4454 -2.45424 1"/>
          <MiddleWire PositionInImageFrame="353.095 289.895 0 1" PositionInProbeFrame="33.1801 19.6347 -3.086 1"/>
          <MiddleWire PositionInImageFrame="445.418 362.454 0 1" PositionInProbeFrame="38.8026 12.6191 -1.46539 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.54358"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.63863"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.55051"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="3.44101 -5.45228"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="10.5655 -7.41181"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="3.10391 -7.17068"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="3.80066 -7.40638"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-5.35286 -5.44675"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="6.14682 -7.74264"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="4.55515 -10.6924"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="13.8576 -6.42809"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="4.54021 -9.1458"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="432.589" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="432.588757"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="93" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="598.799 234.721 0"/>
          <Point WireName="2:I2_f2" Position="481.494 224.351 0"/>
          <Point WireName="3:J2_j2" Position="279.997 212.579 0"/>
          <Point WireName="4:E3_e3" Position="595.606 300.87 0"/>
          <Point WireName="5:F3_j3" Position="351.024 289.541 0"/>
          <Point WireName="6:K3_k3" Position="214.678 278.523 0"/>
          <Point WireName="7:E4_e4" Position="593.085 367.032 0"/>
          <Point WireName="8:J4_f4" Position="446.733 362.202 0"/>
          <Point WireName="9:K4_k4" Position="210.602 347.276 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="481.494 224.351 0 1" PositionInProbeFrame="28.8835 9.50873 -2.04653 1"/>
          <MiddleWire PositionInImageFrame="351.024 289.541 0 1" PositionInProbeFrame="33.1397 19.8555 -2.8492 1"/>
          <MiddleWire PositionInImageFrame="446.733 362.202 0 1" PositionInProbeFrame="38.78 12.5693 -1.20833 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.2109"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.40064"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.32538"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="4.61082 -4.0842"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="10.1801 -7.45026"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="5.26425 -8.01774"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="4.29491 -7.1144"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-3.05386 -4.92046"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="6.71201 -7.61018"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="4.64923 -10.1314"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="12.7042 -6.16006"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="5.51251 -8.03627"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="432.667" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="432.666600"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="94" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="598.358 235.501 0"/>
          <Point WireName="2:I2_f2" Position="481.886 225.079 0"/>
          <Point WireName="3:J2_j2" Position="278.191 212.243 0"/>
          <Point WireName="4:E3_e3" Position="594.588 301.784 0"/>
          <Point WireName="5:F3_j3" Position="349.445 289.478 0"/>
          <Point WireName="6:K3_k3" Position="214.769 277.927 0"/>
          <Point WireName="7:E4_e4" Position="592.431 368.026 0"/>
          <Point WireName="8:J4_f4" Position="448.046 362.702 0"/>
          <Point WireName="9:K4_k4" Position="210.987 346.976 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="481.886 225.079 0 1" PositionInProbeFrame="28.8819 9.25191 -1.84512 1"/>
          <MiddleWire PositionInImageFrame="349.445 289.478 0 1" PositionInProbeFrame="33.1252 19.8107 -2.56913 1"/>
          <MiddleWire PositionInImageFrame="448.046 362.702 0 1" PositionInProbeFrame="38.7788 12.3009 -0.951911 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.97431"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.08079"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.05887"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="2.05165 -2.96492"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="6.28124 -6.47969"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="1.33758 -7.94227"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.17497 -5.83263"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-3.6419 -4.38605"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="4.69908 -7.7527"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="1.91193 -8.74068"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="8.9216 -5.40107"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="3.81094 -7.85356"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="432.745" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="432.744700"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="95" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="598.471 234.661 0"/>
          <Point WireName="2:I2_f2" Position="483.19 225.126 0"/>
          <Point WireName="3:J2_j2" Position="279.04 211.432 0"/>
          <Point WireName="4:E3_e3" Position="594.616 301.563 0"/>
          <Point WireName="5:F3_j3" Position="349.244 288.763 0"/>
          <Point WireName="6:K3_k3" Position="215.501 276.638 0"/>
          <Point WireName="7:E4_e4" Position="593.212 368.026 0"/>
          <Point WireName="8:J4_f4" Position="451.343 362.41 0"/>
          <Point WireName="9:K4_k4" Position="211.596 345.898 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="483.19 225.126 0 1" PositionInProbeFrame="28.7955 9.18981 -1.83441 1"/>
          <MiddleWire PositionInImageFrame="349.244 288.763 0 1" PositionInProbeFrame="33.0345 19.8864 -2.46184 1"/>
          <MiddleWire PositionInImageFrame="451.343 362.41 0 1" PositionInProbeFrame="38.6881 12.0999 -1.12266 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.9434"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.975539"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.23313"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="2.38697 -2.52428"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="6.74128 -5.20823"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="2.40866 -7.45894"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.43118 -4.76206"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-2.10397 -3.71119"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="5.65906 -7.73273"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="2.92582 -7.43787"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="10.9844 -4.46748"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="4.65265 -7.61091"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="432.822" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="432.821771"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="96" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="599.18 233.101 0"/>
          <Point WireName="2:I2_f2" Position="483.575 224.415 0"/>
          <Point WireName="3:J2_j2" Position="278.366 210.774 0"/>
          <Point WireName="4:E3_e3" Position="595.407 300.299 0"/>
          <Point WireName="5:F3_j3" Position="346.654 287.892 0"/>
          <Point WireName="6:K3_k3" Position="213.989 275.863 0"/>
          <Point WireName="7:E4_e4" Position="593.84 367.108 0"/>
          <Point WireName="8:J4_f4" Position="453.012 361.906 0"/>
          <Point WireName="9:K4_k4" Position="209.768 345.282 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="483.575 224.415 0 1" PositionInProbeFrame="28.7003 9.09455 -1.6238 1"/>
          <MiddleWire PositionInImageFrame="346.654 287.892 0 1" PositionInProbeFrame="32.9102 19.9375 -2.50885 1"/>
          <MiddleWire PositionInImageFrame="453.012 361.906 0 1" PositionInProbeFrame="38.5862 11.8515 -1.155 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.722549"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.955554"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.24857"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="1.93199 -2.56206"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="4.7366 -4.45019"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="0.569762 -6.55099"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.06505 -4.49418"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-4.11601 -2.91897"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="2.99028 -6.92452"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="2.40552 -6.81526"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="9.83752 -3.50627"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="1.67536 -6.63558"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="432.9" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="432.900029"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="97" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="598.158 232.102 0"/>
          <Point WireName="2:I2_f2" Position="481.582 223.714 0"/>
          <Point WireName="3:J2_j2" Position="277.277 210.216 0"/>
          <Point WireName="4:E3_e3" Position="594.411 299.528 0"/>
          <Point WireName="5:F3_j3" Position="343.804 286.814 0"/>
          <Point WireName="6:K3_k3" Position="212.098 275.63 0"/>
          <Point WireName="7:E4_e4" Position="592.328 366.143 0"/>
          <Point WireName="8:J4_f4" Position="452.126 361.384 0"/>
          <Point WireName="9:K4_k4" Position="208.173 345.546 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="481.582 223.714 0 1" PositionInProbeFrame="28.699 9.25305 -1.07591 1"/>
          <MiddleWire PositionInImageFrame="343.804 286.814 0 1" PositionInProbeFrame="32.8851 20.0939 -2.36234 1"/>
          <MiddleWire PositionInImageFrame="452.126 361.384 0 1" PositionInProbeFrame="38.5762 11.8638 -0.884241 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.365916"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.783023"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.975093"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="1.48527 -3.11856"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="1.56947 -4.84715"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="0.0496761 -6.77002"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="0.635324 -4.81231"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-3.99463 -3.48559"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="1.65814 -6.82928"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="1.45005 -7.31637"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="7.14814 -3.74802"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="0.630902 -6.03275"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="432.979" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="432.979171"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="98" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="596.342 232.159 0"/>
          <Point WireName="2:I2_f2" Position="482.014 223.577 0"/>
          <Point WireName="3:J2_j2" Position="275.691 209.371 0"/>
          <Point WireName="4:E3_e3" Position="592.765 299.814 0"/>
          <Point WireName="5:F3_j3" Position="341.139 286.039 0"/>
          <Point WireName="6:K3_k3" Position="211.339 274.813 0"/>
          <Point WireName="7:E4_e4" Position="591.235 366.203 0"/>
          <Point WireName="8:J4_f4" Position="452.308 360.996 0"/>
          <Point WireName="9:K4_k4" Position="208.175 343.337 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="482.014 223.577 0 1" PositionInProbeFrame="28.5918 8.98366 -1.21801 1"/>
          <MiddleWire PositionInImageFrame="341.139 286.039 0 1" PositionInProbeFrame="32.7664 20.1334 -2.32893 1"/>
          <MiddleWire PositionInImageFrame="452.308 360.996 0 1" PositionInProbeFrame="38.4791 11.7178 -0.718163 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.371072"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.718916"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.803594"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-1.43226 -1.52458"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-0.512383 -3.51591"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-2.64457 -6.04386"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-2.09724 -2.9754"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-5.78508 -2.57057"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-0.196798 -6.05441"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-0.715717 -5.69296"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="4.32573 -2.66611"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-0.449321 -6.63623"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="433.057" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="433.056886"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="99" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="595.456 231.218 0"/>
          <Point WireName="2:I2_f2" Position="483.893 223.06 0"/>
          <Point WireName="3:J2_j2" Position="274.984 209.595 0"/>
          <Point WireName="4:E3_e3" Position="593.321 299.269 0"/>
          <Point WireName="5:F3_j3" Position="339.56 285.526 0"/>
          <Point WireName="6:K3_k3" Position="211.364 273.886 0"/>
          <Point WireName="7:E4_e4" Position="590.235 365.368 0"/>
          <Point WireName="8:J4_f4" Position="454.308 360.321 0"/>
          <Point WireName="9:K4_k4" Position="207.542 342.219 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="483.893 223.06 0 1" PositionInProbeFrame="28.5759 8.80667 -1.45587 1"/>
          <MiddleWire PositionInImageFrame="339.56 285.526 0 1" PositionInProbeFrame="32.7357 20.3269 -2.30754 1"/>
          <MiddleWire PositionInImageFrame="454.308 360.321 0 1" PositionInProbeFrame="38.4688 11.5397 -0.837529 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.577341"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.672137"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.940209"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-1.65362 -2.30008"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="0.552837 -3.89534"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-2.69563 -5.49693"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-0.842638 -3.34073"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-4.59751 -2.66224"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="0.515665 -6.61263"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-0.984044 -6.3339"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="5.03788 -3.19294"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-0.361841 -7.37197"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="433.134" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="433.134157"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="100" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="593.53 231.764 0"/>
          <Point WireName="2:I2_f2" Position="484.155 223.487 0"/>
          <Point WireName="3:J2_j2" Position="274.746 209.422 0"/>
          <Point WireName="4:E3_e3" Position="592.732 299.853 0"/>
          <Point WireName="5:F3_j3" Position="337.237 285.54 0"/>
          <Point WireName="6:K3_k3" Position="210.656 273.139 0"/>
          <Point WireName="7:E4_e4" Position="588.508 365.75 0"/>
          <Point WireName="8:J4_f4" Position="455.399 360.65 0"/>
          <Point WireName="9:K4_k4" Position="206.462 341.373 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="484.155 223.487 0 1" PositionInProbeFrame="28.5846 8.62367 -1.41171 1"/>
          <MiddleWire PositionInImageFrame="337.237 285.54 0 1" PositionInProbeFrame="32.7271 20.4029 -2.19408 1"/>
          <MiddleWire PositionInImageFrame="455.399 360.65 0 1" PositionInProbeFrame="38.477 11.2759 -0.845295 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.611439"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.561582"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.997826"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-4.35451 -1.71206"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-1.67336 -3.50411"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-3.71231 -5.56616"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-2.19131 -2.69208"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-5.24863 -2.39315"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-0.956043 -7.21988"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-3.45316 -5.8636"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="3.00536 -2.8845"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-2.18843 -8.05354"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="433.213" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="433.212800"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="101" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="592.599 232.477 0"/>
          <Point WireName="2:I2_f2" Position="484.467 224.53 0"/>
          <Point WireName="3:J2_j2" Position="272.656 209.105 0"/>
          <Point WireName="4:E3_e3" Position="592.992 300.211 0"/>
          <Point WireName="5:F3_j3" Position="334.588 285.96 0"/>
          <Point WireName="6:K3_k3" Position="210.456 273.206 0"/>
          <Point WireName="7:E4_e4" Position="587.061 366.016 0"/>
          <Point WireName="8:J4_f4" Position="456.519 361.901 0"/>
          <Point WireName="9:K4_k4" Position="205.998 341.776 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="484.467 224.53 0 1" PositionInProbeFrame="28.7043 8.47345 -1.71961 1"/>
          <MiddleWire PositionInImageFrame="334.588 285.96 0 1" PositionInProbeFrame="32.8219 20.5795 -2.57354 1"/>
          <MiddleWire PositionInImageFrame="456.519 361.901 0 1" PositionInProbeFrame="38.5997 11.0781 -1.1421 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.942234"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.924518"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.33623"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-5.27032 -2.71663"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-1.41462 -4.21993"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-5.78224 -7.70822"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-1.93266 -4.03658"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-7.76244 -3.75468"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-1.15187 -8.98522"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-4.91977 -7.28657"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="3.94208 -3.38"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-2.66542 -9.46983"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="433.291" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="433.290914"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="102" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="593.799 231.353 0"/>
          <Point WireName="2:I2_f2" Position="487.448 223.91 0"/>
          <Point WireName="3:J2_j2" Position="275.007 208.654 0"/>
          <Point WireName="4:E3_e3" Position="593.365 299.541 0"/>
          <Point WireName="5:F3_j3" Position="332.226 285.334 0"/>
          <Point WireName="6:K3_k3" Position="210.26 273.602 0"/>
          <Point WireName="7:E4_e4" Position="587.409 364.722 0"/>
          <Point WireName="8:J4_f4" Position="459.053 361.386 0"/>
          <Point WireName="9:K4_k4" Position="205.863 341.823 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="487.448 223.91 0 1" PositionInProbeFrame="28.493 8.46837 -1.80169 1"/>
          <MiddleWire PositionInImageFrame="332.226 285.334 0 1" PositionInProbeFrame="32.5821 20.8653 -2.74747 1"/>
          <MiddleWire PositionInImageFrame="459.053 361.386 0 1" PositionInProbeFrame="38.3887 10.9959 -1.28147 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.905355"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.03323"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.43862"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-2.57712 -0.90878"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="1.90772 -1.95797"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-1.93466 -5.18103"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-0.0597361 -1.76082"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-6.95416 -1.30144"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="0.15615 -5.58776"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-3.06561 -5.61953"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="6.38089 -1.00727"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-1.29023 -6.40756"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="433.369" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="433.369271"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="103" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="593.746 231.994 0"/>
          <Point WireName="2:I2_f2" Position="487.997 224.094 0"/>
          <Point WireName="3:J2_j2" Position="275.375 208.541 0"/>
          <Point WireName="4:E3_e3" Position="592.901 300.294 0"/>
          <Point WireName="5:F3_j3" Position="331.861 285.043 0"/>
          <Point WireName="6:K3_k3" Position="210.822 273.401 0"/>
          <Point WireName="7:E4_e4" Position="586.976 365.173 0"/>
          <Point WireName="8:J4_f4" Position="460.183 361.701 0"/>
          <Point WireName="9:K4_k4" Position="206.307 341.361 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="487.997 224.094 0 1" PositionInProbeFrame="28.4363 8.53229 -1.70105 1"/>
          <MiddleWire PositionInImageFrame="331.861 285.043 0 1" PositionInProbeFrame="32.507 21.0166 -2.63691 1"/>
          <MiddleWire PositionInImageFrame="460.183 361.701 0 1" PositionInProbeFrame="38.3275 10.9963 -1.26502 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.783242"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.914772"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.41906"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-1.45362 0.515776"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="2.63923 -0.937184"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-0.39296 -4.18874"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="0.707263 -0.196407"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-4.57664 -0.436339"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="1.94614 -4.59161"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-2.21254 -4.33036"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="7.34414 0.200542"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="0.436823 -5.64457"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="433.447" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="433.446700"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="104" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="594.293 231.472 0"/>
          <Point WireName="2:I2_f2" Position="489.149 223.152 0"/>
          <Point WireName="3:J2_j2" Position="275.374 207.439 0"/>
          <Point WireName="4:E3_e3" Position="592.598 299.809 0"/>
          <Point WireName="5:F3_j3" Position="330.288 283.676 0"/>
          <Point WireName="6:K3_k3" Position="212.072 272.529 0"/>
          <Point WireName="7:E4_e4" Position="586.781 364.873 0"/>
          <Point WireName="8:J4_f4" Position="461.619 361.234 0"/>
          <Point WireName="9:K4_k4" Position="206.844 340.028 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="489.149 223.152 0 1" PositionInProbeFrame="28.4087 8.56612 -1.72552 1"/>
          <MiddleWire PositionInImageFrame="330.288 283.676 0 1" PositionInProbeFrame="32.4436 21.2812 -2.88257 1"/>
          <MiddleWire PositionInImageFrame="461.619 361.234 0 1" PositionInProbeFrame="38.2989 10.9804 -1.33891 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.799184"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.14648"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.48849"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="0.323166 0.350335"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="4.33326 -1.50871"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="0.832003 -4.77439"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.66363 -0.31307"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-3.88875 -1.24787"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="4.45071 -4.90383"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-1.11779 -4.24956"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="9.10066 0.124131"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="2.25865 -6.40554"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="433.526" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="433.525529"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="105" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="595.937 230.272 0"/>
          <Point WireName="2:I2_f2" Position="490.445 223.16 0"/>
          <Point WireName="3:J2_j2" Position="275.805 206.268 0"/>
          <Point WireName="4:E3_e3" Position="593.21 298.874 0"/>
          <Point WireName="5:F3_j3" Position="329.562 282.452 0"/>
          <Point WireName="6:K3_k3" Position="213.218 271.49 0"/>
          <Point WireName="7:E4_e4" Position="588.3 364.16 0"/>
          <Point WireName="8:J4_f4" Position="464.997 360.684 0"/>
          <Point WireName="9:K4_k4" Position="207.453 338.952 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="490.445 223.16 0 1" PositionInProbeFrame="28.5133 8.58719 -1.69971 1"/>
          <MiddleWire PositionInImageFrame="329.562 282.452 0 1" PositionInProbeFrame="32.5233 21.4299 -3.10576 1"/>
          <MiddleWire PositionInImageFrame="464.997 360.684 0 1" PositionInProbeFrame="38.3992 10.8203 -1.61057 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.808986"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.37568"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.78069"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="2.31184 -2.28059"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="5.76852 -2.93165"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="1.60662 -7.34235"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="2.62644 -2.67702"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-3.96768 -3.85482"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="5.94693 -7.32991"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="0.758006 -6.38874"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="12.5498 -1.85326"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="3.22313 -8.86536"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="433.605" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="433.604743"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="106" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="596.832 229.246 0"/>
          <Point WireName="2:I2_f2" Position="492.53 222.736 0"/>
          <Point WireName="3:J2_j2" Position="277.329 205.29 0"/>
          <Point WireName="4:E3_e3" Position="593.688 297.087 0"/>
          <Point WireName="5:F3_j3" Position="328.588 281.433 0"/>
          <Point WireName="6:K3_k3" Position="213.685 270.877 0"/>
          <Point WireName="7:E4_e4" Position="590.388 362.646 0"/>
          <Point WireName="8:J4_f4" Position="467.143 359.547 0"/>
          <Point WireName="9:K4_k4" Position="207.805 337.777 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="492.53 222.736 0 1" PositionInProbeFrame="28.5074 8.49733 -1.89736 1"/>
          <MiddleWire PositionInImageFrame="328.588 281.433 0 1" PositionInProbeFrame="32.4999 21.5325 -3.33098 1"/>
          <MiddleWire PositionInImageFrame="467.143 359.547 0 1" PositionInProbeFrame="38.3964 10.7716 -1.69337 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.02927"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.58945"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.87887"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="3.26382 -3.30125"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="7.87007 -3.33573"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="3.18754 -8.26262"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="3.17056 -4.45491"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-4.79853 -4.81911"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="6.47943 -7.87113"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="2.92044 -7.89052"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="14.6977 -2.96061"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="3.65043 -9.96592"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="433.683" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="433.682829"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="107" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="597.778 228.939 0"/>
          <Point WireName="2:I2_f2" Position="494.257 222.34 0"/>
          <Point WireName="3:J2_j2" Position="277.965 206.007 0"/>
          <Point WireName="4:E3_e3" Position="595.111 296.699 0"/>
          <Point WireName="5:F3_j3" Position="327.86 280.78 0"/>
          <Point WireName="6:K3_k3" Position="213.581 270.77 0"/>
          <Point WireName="7:E4_e4" Position="591.075 361.644 0"/>
          <Point WireName="8:J4_f4" Position="469.914 358.697 0"/>
          <Point WireName="9:K4_k4" Position="208.168 337.853 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="494.257 222.34 0 1" PositionInProbeFrame="28.5025 8.42346 -2.05866 1"/>
          <MiddleWire PositionInImageFrame="327.86 280.78 0 1" PositionInProbeFrame="32.4815 21.6125 -3.4976 1"/>
          <MiddleWire PositionInImageFrame="469.914 358.697 0 1" PositionInProbeFrame="38.3907 10.5844 -2.00588 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.21114"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.74818"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="2.21216"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="4.26617 -3.60261"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="9.60225 -3.71066"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="3.88058 -7.49013"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="4.65745 -4.83212"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-5.36597 -5.41488"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="6.43993 -7.90753"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="3.6807 -8.87652"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="17.451 -3.77928"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="4.08583 -9.81436"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="433.76" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="433.760186"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="108" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="597.149 229.58 0"/>
          <Point WireName="2:I2_f2" Position="495.109 222.73 0"/>
          <Point WireName="3:J2_j2" Position="278.178 204.985 0"/>
          <Point WireName="4:E3_e3" Position="595.255 297.273 0"/>
          <Point WireName="5:F3_j3" Position="326.18 279.85 0"/>
          <Point WireName="6:K3_k3" Position="214.014 269.664 0"/>
          <Point WireName="7:E4_e4" Position="591.066 362.403 0"/>
          <Point WireName="8:J4_f4" Position="472.426 359.007 0"/>
          <Point WireName="9:K4_k4" Position="209.58 337.669 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="495.109 222.73 0 1" PositionInProbeFrame="28.4353 8.46637 -1.38576 1"/>
          <MiddleWire PositionInImageFrame="326.18 279.85 0 1" PositionInProbeFrame="32.3625 21.92 -2.84699 1"/>
          <MiddleWire PositionInImageFrame="472.426 359.007 0 1" PositionInProbeFrame="38.3193 10.5816 -1.34646 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.62609"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.16259"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.6"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="4.7847 -1.69332"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="7.13164 -2.07056"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="5.24686 -6.48026"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="6.0747 -2.92039"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="0.865816 -3.98081"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="8.15274 -6.7591"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="5.06916 -6.71086"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="15.0752 -2.12923"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="6.90338 -7.67411"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="433.839" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="433.839086"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="109" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="597.217 228.967 0"/>
          <Point WireName="2:I2_f2" Position="496.473 221.749 0"/>
          <Point WireName="3:J2_j2" Position="278.349 203.05 0"/>
          <Point WireName="4:E3_e3" Position="594.798 297.068 0"/>
          <Point WireName="5:F3_j3" Position="324.827 278.544 0"/>
          <Point WireName="6:K3_k3" Position="213.817 268.835 0"/>
          <Point WireName="7:E4_e4" Position="591.125 362.039 0"/>
          <Point WireName="8:J4_f4" Position="474.513 358.449 0"/>
          <Point WireName="9:K4_k4" Position="209.752 337.426 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="496.473 221.749 0 1" PositionInProbeFrame="28.5032 8.41319 -1.06265 1"/>
          <MiddleWire PositionInImageFrame="324.827 278.544 0 1" PositionInProbeFrame="32.4055 22.067 -2.40972 1"/>
          <MiddleWire PositionInImageFrame="474.513 358.449 0 1" PositionInProbeFrame="38.3868 10.4817 -1.03666 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.518019"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.863052"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.34167"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="5.11356 -3.04826"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="6.0427 -3.84383"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="5.69217 -8.78711"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="5.93397 -3.82885"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="3.90183 -5.42832"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="8.28848 -7.84828"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="5.50066 -7.74061"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="13.7311 -3.44455"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="7.4629 -8.1394"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="433.917" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="433.916643"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="110" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="597.043 228.383 0"/>
          <Point WireName="2:I2_f2" Position="497.321 221.819 0"/>
          <Point WireName="3:J2_j2" Position="277.231 202.662 0"/>
          <Point WireName="4:E3_e3" Position="593.153 297.383 0"/>
          <Point WireName="5:F3_j3" Position="322.355 278.107 0"/>
          <Point WireName="6:K3_k3" Position="212.95 267.468 0"/>
          <Point WireName="7:E4_e4" Position="590.979 362.011 0"/>
          <Point WireName="8:J4_f4" Position="475.471 359.14 0"/>
          <Point WireName="9:K4_k4" Position="209.221 336.794 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="497.321 221.819 0 1" PositionInProbeFrame="28.4646 8.31969 -1.18014 1"/>
          <MiddleWire PositionInImageFrame="322.355 278.107 0 1" PositionInProbeFrame="32.356 22.1888 -2.45462 1"/>
          <MiddleWire PositionInImageFrame="475.471 359.14 0 1" PositionInProbeFrame="38.3515 10.4001 -1.06019 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.535"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.827866"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.36431"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="5.20647 -3.04158"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="6.38841 -3.25229"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="4.858 -8.64787"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="4.53671 -2.91496"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="2.87105 -5.24591"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="7.69037 -8.69313"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="5.58308 -7.15955"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="13.838 -2.23847"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="7.18169 -8.23971"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="433.996" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="433.995743"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="111" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="595.52 227.608 0"/>
          <Point WireName="2:I2_f2" Position="499.189 221.587 0"/>
          <Point WireName="3:J2_j2" Position="277.771 203.534 0"/>
          <Point WireName="4:E3_e3" Position="592.913 297.006 0"/>
          <Point WireName="5:F3_j3" Position="318.21 278.978 0"/>
          <Point WireName="6:K3_k3" Position="213.117 268.395 0"/>
          <Point WireName="7:E4_e4" Position="591.638 361.312 0"/>
          <Point WireName="8:J4_f4" Position="477.768 359.264 0"/>
          <Point WireName="9:K4_k4" Position="208.807 337.527 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="499.189 221.587 0 1" PositionInProbeFrame="28.4452 7.97565 -1.34972 1"/>
          <MiddleWire PositionInImageFrame="318.21 278.978 0 1" PositionInProbeFrame="32.2916 22.3815 -2.7161 1"/>
          <MiddleWire PositionInImageFrame="477.768 359.264 0 1" PositionInProbeFrame="38.3378 10.1364 -0.945447 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.566294"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.91353"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.25028"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="2.17692 -3.36469"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="4.97378 -3.15858"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="3.91623 -7.37004"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="2.77409 -2.81749"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-0.103748 -3.7705"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="6.36339 -7.3452"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="4.7022 -7.36198"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="12.1025 -1.79227"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="5.25753 -7.06459"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="434.073" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="434.073186"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="112" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="596.544 228.634 0"/>
          <Point WireName="2:I2_f2" Position="500.927 221.959 0"/>
          <Point WireName="3:J2_j2" Position="276.018 202.856 0"/>
          <Point WireName="4:E3_e3" Position="594.856 297.137 0"/>
          <Point WireName="5:F3_j3" Position="314.782 278.13 0"/>
          <Point WireName="6:K3_k3" Position="213.602 267.908 0"/>
          <Point WireName="7:E4_e4" Position="591.338 362.032 0"/>
          <Point WireName="8:J4_f4" Position="480.521 359.752 0"/>
          <Point WireName="9:K4_k4" Position="207.985 336.979 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="500.927 221.959 0 1" PositionInProbeFrame="28.4423 7.73127 -1.37336 1"/>
          <MiddleWire PositionInImageFrame="314.782 278.13 0 1" PositionInProbeFrame="32.2398 22.5726 -3.11069 1"/>
          <MiddleWire PositionInImageFrame="480.521 359.752 0 1" PositionInProbeFrame="38.3377 9.74822 -1.12859 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.569095"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.2256"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.42992"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="1.6312 -2.12819"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="3.84327 -2.67373"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="0.609461 -7.88906"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="3.13215 -2.46021"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-3.16447 -4.31535"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="5.2847 -7.66833"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="2.80436 -6.40119"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="11.4442 -1.19711"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="2.85688 -7.43337"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="434.151" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="434.151286"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="113" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="595.294 229.381 0"/>
          <Point WireName="2:I2_f2" Position="503.288 222.979 0"/>
          <Point WireName="3:J2_j2" Position="275.647 204.039 0"/>
          <Point WireName="4:E3_e3" Position="594.501 297.826 0"/>
          <Point WireName="5:F3_j3" Position="313.208 278.937 0"/>
          <Point WireName="6:K3_k3" Position="213.112 268.652 0"/>
          <Point WireName="7:E4_e4" Position="590.784 362.572 0"/>
          <Point WireName="8:J4_f4" Position="482.505 360.779 0"/>
          <Point WireName="9:K4_k4" Position="207.762 337.504 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="503.288 222.979 0 1" PositionInProbeFrame="28.3945 7.51635 -1.66084 1"/>
          <MiddleWire PositionInImageFrame="313.208 278.937 0 1" PositionInProbeFrame="32.1819 22.7397 -2.90248 1"/>
          <MiddleWire PositionInImageFrame="482.505 360.779 0 1" PositionInProbeFrame="38.295 9.62727 -1.09153 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.855163"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.01686"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.42238"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="1.24782 -0.608464"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="5.1596 -0.989743"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="1.08994 -5.89695"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="3.6647 -0.977122"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-1.20225 -2.51533"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="5.66268 -6.08586"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="3.15786 -5.04388"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="11.6978 0.495575"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="3.52328 -6.04736"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="434.23" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="434.230257"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="114" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="595.166 230.415 0"/>
          <Point WireName="2:I2_f2" Position="503.822 223.877 0"/>
          <Point WireName="3:J2_j2" Position="274.057 204.883 0"/>
          <Point WireName="4:E3_e3" Position="593.36 298.831 0"/>
          <Point WireName="5:F3_j3" Position="310.78 278.797 0"/>
          <Point WireName="6:K3_k3" Position="212.399 268.768 0"/>
          <Point WireName="7:E4_e4" Position="589.69 363.624 0"/>
          <Point WireName="8:J4_f4" Position="483.039 361.56 0"/>
          <Point WireName="9:K4_k4" Position="207.614 337.658 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="503.822 223.877 0 1" PositionInProbeFrame="28.3562 7.49983 -1.51296 1"/>
          <MiddleWire PositionInImageFrame="310.78 278.797 0 1" PositionInProbeFrame="32.123 22.934 -2.77238 1"/>
          <MiddleWire PositionInImageFrame="483.039 361.56 0 1" PositionInProbeFrame="38.2567 9.59012 -0.907971 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.721888"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.872473"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.26022"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="1.84859 1.11845"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="4.64905 0.499824"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="0.246106 -4.32379"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="3.2558 0.750352"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-0.203861 -1.73312"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="5.7022 -5.2047"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="2.79907 -3.23977"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="10.4429 1.88252"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="4.13087 -5.09848"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="434.323" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="434.322686"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="115" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="593.725 232.66 0"/>
          <Point WireName="2:I2_f2" Position="505.022 226.836 0"/>
          <Point WireName="3:J2_j2" Position="273.368 206.849 0"/>
          <Point WireName="4:E3_e3" Position="591.769 300.967 0"/>
          <Point WireName="5:F3_j3" Position="305.456 280.121 0"/>
          <Point WireName="6:K3_k3" Position="209.76 270.102 0"/>
          <Point WireName="7:E4_e4" Position="587.733 365.148 0"/>
          <Point WireName="8:J4_f4" Position="483.996 363.783 0"/>
          <Point WireName="9:K4_k4" Position="205.464 340.438 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="505.022 226.836 0 1" PositionInProbeFrame="28.4265 7.34019 -1.33068 1"/>
          <MiddleWire PositionInImageFrame="305.456 280.121 0 1" PositionInProbeFrame="32.1335 23.214 -2.4643 1"/>
          <MiddleWire PositionInImageFrame="483.996 363.783 0 1" PositionInProbeFrame="38.3242 9.41251 -0.613081 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.607428"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.501219"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.0089"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="0.598677 2.56546"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="2.86124 2.62284"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-0.186763 -2.58447"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.92862 2.15513"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-0.0305817 -0.307484"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.40546 -3.91711"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="1.17879 -2.3815"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="7.12763 3.3449"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="2.39436 -2.29825"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="434.479" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="434.479057"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="116" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="593.17 235.271 0"/>
          <Point WireName="2:I2_f2" Position="505.121 230.296 0"/>
          <Point WireName="3:J2_j2" Position="273.36 208.095 0"/>
          <Point WireName="4:E3_e3" Position="590.14 304.138 0"/>
          <Point WireName="5:F3_j3" Position="302.352 281.558 0"/>
          <Point WireName="6:K3_k3" Position="208.837 270.395 0"/>
          <Point WireName="7:E4_e4" Position="585.772 368.564 0"/>
          <Point WireName="8:J4_f4" Position="485.176 366.581 0"/>
          <Point WireName="9:K4_k4" Position="204.225 341.594 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="505.121 230.296 0 1" PositionInProbeFrame="28.5094 7.3168 -1.08352 1"/>
          <MiddleWire PositionInImageFrame="302.352 281.558 0 1" PositionInProbeFrame="32.1826 23.3806 -2.39525 1"/>
          <MiddleWire PositionInImageFrame="485.176 366.581 0 1" PositionInProbeFrame="38.4094 9.18996 -0.677708 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.516058"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.400853"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.14497"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="0.104294 4.13381"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="1.3434 4.99601"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-0.138593 -2.14967"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="0.407453 4.31029"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="-0.548542 0.482808"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="2.58418 -4.36249"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-0.628255 0.0456199"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="6.09601 5.07941"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="1.3052 -1.85306"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="434.555" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="434.554732"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="117" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="592.112 237.208 0"/>
          <Point WireName="2:I2_f2" Position="503.848 232.01 0"/>
          <Point WireName="3:J2_j2" Position="273.69 209.492 0"/>
          <Point WireName="4:E3_e3" Position="589.44 305.57 0"/>
          <Point WireName="5:F3_j3" Position="300.718 283.359 0"/>
          <Point WireName="6:K3_k3" Position="208.383 271.13 0"/>
          <Point WireName="7:E4_e4" Position="584.267 370.252 0"/>
          <Point WireName="8:J4_f4" Position="486.058 368.576 0"/>
          <Point WireName="9:K4_k4" Position="203.741 343.058 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="503.848 232.01 0 1" PositionInProbeFrame="28.5814 7.47948 -0.639888 1"/>
          <MiddleWire PositionInImageFrame="300.718 283.359 0 1" PositionInProbeFrame="32.2304 23.5657 -2.22031 1"/>
          <MiddleWire PositionInImageFrame="486.058 368.576 0 1" PositionInProbeFrame="38.4845 9.12179 -0.66091 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.424022"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.302215"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.17977"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="0.163203 5.09771"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-0.332681 5.71268"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="1.30814 -1.45388"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="0.874213 4.79285"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="1.27225 1.73049"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.29705 -4.24953"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-0.916181 0.808135"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="6.05655 6.09806"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="2.03836 -0.987632"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="434.647" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="434.646888"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="118" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="591.062 238.027 0"/>
          <Point WireName="2:I2_f2" Position="503.763 233.462 0"/>
          <Point WireName="3:J2_j2" Position="272.462 210.882 0"/>
          <Point WireName="4:E3_e3" Position="589.162 306.804 0"/>
          <Point WireName="5:F3_j3" Position="298.43 284.391 0"/>
          <Point WireName="6:K3_k3" Position="207.445 271.206 0"/>
          <Point WireName="7:E4_e4" Position="583.388 371.286 0"/>
          <Point WireName="8:J4_f4" Position="486.337 369.964 0"/>
          <Point WireName="9:K4_k4" Position="203.371 343.369 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="503.763 233.462 0 1" PositionInProbeFrame="28.609 7.39121 -0.504831 1"/>
          <MiddleWire PositionInImageFrame="298.43 284.391 0 1" PositionInProbeFrame="32.2208 23.6778 -2.06981 1"/>
          <MiddleWire PositionInImageFrame="486.337 369.964 0 1" PositionInProbeFrame="38.5112 9.04906 -0.457274 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.539974"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.247563"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.05098"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-1.09187 5.5571"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-2.22023 6.81736"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-0.109815 0.014589"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="0.461159 5.69043"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="1.38753 2.99234"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="2.24205 -3.98517"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-1.86093 1.52838"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="4.02738 7.16469"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="1.62084 -0.465182"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="434.737" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="434.736677"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="119" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="590.582 238.485 0"/>
          <Point WireName="2:I2_f2" Position="505.065 233.276 0"/>
          <Point WireName="3:J2_j2" Position="272.282 211.308 0"/>
          <Point WireName="4:E3_e3" Position="588.836 307.211 0"/>
          <Point WireName="5:F3_j3" Position="297.882 284.539 0"/>
          <Point WireName="6:K3_k3" Position="207.014 271.593 0"/>
          <Point WireName="7:E4_e4" Position="583.152 371.458 0"/>
          <Point WireName="8:J4_f4" Position="486.908 370.024 0"/>
          <Point WireName="9:K4_k4" Position="203.004 343.854 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="505.065 233.276 0 1" PositionInProbeFrame="28.6232 7.36512 -0.501843 1"/>
          <MiddleWire PositionInImageFrame="297.882 284.539 0 1" PositionInProbeFrame="32.2041 23.8202 -1.72437 1"/>
          <MiddleWire PositionInImageFrame="486.908 370.024 0 1" PositionInProbeFrame="38.5216 9.11684 -0.220571 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.507505"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.439962"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.843953"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-0.244498 5.79183"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-1.24509 6.43642"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="1.03347 0.748386"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.55841 5.90301"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="4.81917 3.60794"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.22985 -3.15373"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-0.577952 1.53639"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="3.77359 7.06965"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="2.76771 0.492586"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="434.826" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="434.826317"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="120" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="590.429 239.48 0"/>
          <Point WireName="2:I2_f2" Position="504.89 234.133 0"/>
          <Point WireName="3:J2_j2" Position="271.469 211.282 0"/>
          <Point WireName="4:E3_e3" Position="588.378 307.952 0"/>
          <Point WireName="5:F3_j3" Position="297.252 284.615 0"/>
          <Point WireName="6:K3_k3" Position="205.686 272.004 0"/>
          <Point WireName="7:E4_e4" Position="583.005 372.402 0"/>
          <Point WireName="8:J4_f4" Position="486.593 370.584 0"/>
          <Point WireName="9:K4_k4" Position="201.532 344.12 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="504.89 234.133 0 1" PositionInProbeFrame="28.7904 7.41323 -0.272711 1"/>
          <MiddleWire PositionInImageFrame="297.252 284.615 0 1" PositionInProbeFrame="32.3466 23.8581 -1.39035 1"/>
          <MiddleWire PositionInImageFrame="486.593 370.584 0 1" PositionInProbeFrame="38.6856 9.18337 0.0246019 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.552881"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.678304"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.576604"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="0.163604 4.39962"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-2.02825 4.97862"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="0.740954 -1.07931"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.77843 4.27506"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="6.47659 1.9717"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="2.531 -4.40951"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="0.0708071 0.128341"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="2.64595 5.34891"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="2.04173 -0.890209"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="434.914" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="434.914109"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="121" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="589.47 240.318 0"/>
          <Point WireName="2:I2_f2" Position="504.23 235.267 0"/>
          <Point WireName="3:J2_j2" Position="271.308 212.228 0"/>
          <Point WireName="4:E3_e3" Position="587.611 308.884 0"/>
          <Point WireName="5:F3_j3" Position="296.957 285.765 0"/>
          <Point WireName="6:K3_k3" Position="206.057 272.812 0"/>
          <Point WireName="7:E4_e4" Position="581.873 373.365 0"/>
          <Point WireName="8:J4_f4" Position="485.902 372.253 0"/>
          <Point WireName="9:K4_k4" Position="202.043 345.057 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="504.23 235.267 0 1" PositionInProbeFrame="28.9916 7.69044 0.202274 1"/>
          <MiddleWire PositionInImageFrame="296.957 285.765 0 1" PositionInProbeFrame="32.5015 24.1778 -0.962758 1"/>
          <MiddleWire PositionInImageFrame="485.902 372.253 0 1" PositionInProbeFrame="38.8815 9.49284 0.525906 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.950843"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.16669"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.398356"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="2.43221 2.30717"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-1.81291 3.23026"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="3.73864 -2.21898"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="4.41196 2.30302"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="12.7935 1.24161"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="6.21973 -5.49235"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="2.51184 -1.78497"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="2.32487 4.16749"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="6.0443 -1.81691"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="435.083" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="435.082675"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="122" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="589.44 240.627 0"/>
          <Point WireName="2:I2_f2" Position="504.338 235.267 0"/>
          <Point WireName="3:J2_j2" Position="271.145 212.647 0"/>
          <Point WireName="4:E3_e3" Position="587.636 309.185 0"/>
          <Point WireName="5:F3_j3" Position="296.859 286.33 0"/>
          <Point WireName="6:K3_k3" Position="205.522 273.668 0"/>
          <Point WireName="7:E4_e4" Position="582.01 373.536 0"/>
          <Point WireName="8:J4_f4" Position="486.086 372.058 0"/>
          <Point WireName="9:K4_k4" Position="200.837 345.611 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="504.338 235.267 0 1" PositionInProbeFrame="29.0897 7.67004 0.439223 1"/>
          <MiddleWire PositionInImageFrame="296.859 286.33 0 1" PositionInProbeFrame="32.5826 24.1564 -0.638809 1"/>
          <MiddleWire PositionInImageFrame="486.086 372.058 0 1" PositionInProbeFrame="38.978 9.46611 0.751266 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.15472"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.45296"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.41996"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="2.089 1.23068"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-3.20617 1.8514"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="3.24536 -2.80757"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="4.19775 1.2393"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="14.2064 0.92834"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="5.42543 -5.54626"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="2.48388 -2.95815"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="0.672988 2.6171"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="4.653 -2.15204"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="435.167" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="435.167225"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="123" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="589.596 240.65 0"/>
          <Point WireName="2:I2_f2" Position="502.924 235.365 0"/>
          <Point WireName="3:J2_j2" Position="270.737 213.561 0"/>
          <Point WireName="4:E3_e3" Position="587.39 309.39 0"/>
          <Point WireName="5:F3_j3" Position="298.445 287.356 0"/>
          <Point WireName="6:K3_k3" Position="205.133 275.586 0"/>
          <Point WireName="7:E4_e4" Position="581.98 373.889 0"/>
          <Point WireName="8:J4_f4" Position="485.192 371.859 0"/>
          <Point WireName="9:K4_k4" Position="200.08 346.907 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="502.924 235.365 0 1" PositionInProbeFrame="29.0725 7.83257 0.839988 1"/>
          <MiddleWire PositionInImageFrame="298.445 287.356 0 1" PositionInProbeFrame="32.583 24.0626 -0.228992 1"/>
          <MiddleWire PositionInImageFrame="485.192 371.859 0 1" PositionInProbeFrame="38.9618 9.56548 0.966993 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.56903"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.83211"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.610469"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="2.60765 1.41321"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-4.79391 2.10147"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="3.19149 -1.60323"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="4.3389 1.60513"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="16.9269 2.29418"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="5.41276 -3.31119"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="2.86501 -2.44438"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-0.515199 2.56464"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="4.29705 -0.538465"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="435.252" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="435.252079"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="124" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="588.524 242.108 0"/>
          <Point WireName="2:I2_f2" Position="502.353 236.48 0"/>
          <Point WireName="3:J2_j2" Position="268.899 214.133 0"/>
          <Point WireName="4:E3_e3" Position="586.004 310.915 0"/>
          <Point WireName="5:F3_j3" Position="300.475 287.419 0"/>
          <Point WireName="6:K3_k3" Position="204.451 277.347 0"/>
          <Point WireName="7:E4_e4" Position="580.859 375.455 0"/>
          <Point WireName="8:J4_f4" Position="482.263 372.718 0"/>
          <Point WireName="9:K4_k4" Position="199.843 347.219 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="502.353 236.48 0 1" PositionInProbeFrame="29.1756 7.79676 0.707197 1"/>
          <MiddleWire PositionInImageFrame="300.475 287.419 0 1" PositionInProbeFrame="32.7107 23.9011 0.219188 1"/>
          <MiddleWire PositionInImageFrame="482.263 372.718 0 1" PositionInProbeFrame="39.0539 9.76999 1.28475 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.41723"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.24773"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.897357"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="1.83483 1.47529"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-5.06761 1.82764"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="1.64702 -2.39883"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="3.25858 1.73437"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="19.2338 0.985514"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="5.02946 -2.91342"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="2.05654 -2.27472"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-3.12592 2.03551"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="4.36559 -1.58966"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="435.333" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="435.333480"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="125" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="587.933 243.646 0"/>
          <Point WireName="2:I2_f2" Position="498.805 237.496 0"/>
          <Point WireName="3:J2_j2" Position="267.155 215.93 0"/>
          <Point WireName="4:E3_e3" Position="584.951 311.927 0"/>
          <Point WireName="5:F3_j3" Position="300.302 289.937 0"/>
          <Point WireName="6:K3_k3" Position="203.165 279.351 0"/>
          <Point WireName="7:E4_e4" Position="580.073 377.342 0"/>
          <Point WireName="8:J4_f4" Position="477.008 374.416 0"/>
          <Point WireName="9:K4_k4" Position="197.65 348.052 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="498.805 237.496 0 1" PositionInProbeFrame="29.1825 7.94288 1.1943 1"/>
          <MiddleWire PositionInImageFrame="300.302 289.937 0 1" PositionInProbeFrame="32.7354 23.7325 0.342578 1"/>
          <MiddleWire PositionInImageFrame="477.008 374.416 0 1" PositionInProbeFrame="39.0517 10.0334 1.85142 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.91601"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.31795"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.47684"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="0.0915391 2.79551"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-9.45076 2.66137"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-1.25028 -0.776058"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.06111 2.53045"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="17.478 3.29626"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="2.59788 -1.07233"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="0.134932 -0.600981"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-9.10791 3.56482"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="1.03503 -0.918118"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="435.415" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="435.415048"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="126" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="586.087 245.231 0"/>
          <Point WireName="2:I2_f2" Position="495.272 238.564 0"/>
          <Point WireName="3:J2_j2" Position="265.554 217.348 0"/>
          <Point WireName="4:E3_e3" Position="583.559 313.312 0"/>
          <Point WireName="5:F3_j3" Position="300.407 292.16 0"/>
          <Point WireName="6:K3_k3" Position="201.852 280.671 0"/>
          <Point WireName="7:E4_e4" Position="578.642 378.07 0"/>
          <Point WireName="8:J4_f4" Position="472.835 376.187 0"/>
          <Point WireName="9:K4_k4" Position="195.507 349.056 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="495.272 238.564 0 1" PositionInProbeFrame="29.1587 8.18362 1.51003 1"/>
          <MiddleWire PositionInImageFrame="300.407 292.16 0 1" PositionInProbeFrame="32.731 23.7111 0.535928 1"/>
          <MiddleWire PositionInImageFrame="472.835 376.187 0 1" PositionInProbeFrame="39.0227 10.3355 2.18854 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.26063"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.49882"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.8562"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-0.673794 4.58381"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-11.747 3.95429"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-1.77736 0.883774"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="0.757503 4.11822"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="18.4259 5.74014"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="2.36693 0.495931"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-0.199628 0.330107"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-11.9711 5.56582"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-0.0181019 0.33422"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="435.496" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="435.496257"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="127" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="584.996 245.996 0"/>
          <Point WireName="2:I2_f2" Position="493.647 238.492 0"/>
          <Point WireName="3:J2_j2" Position="265.043 217.395 0"/>
          <Point WireName="4:E3_e3" Position="582.879 313.896 0"/>
          <Point WireName="5:F3_j3" Position="300.661 292.711 0"/>
          <Point WireName="6:K3_k3" Position="200.891 281.343 0"/>
          <Point WireName="7:E4_e4" Position="578.879 379.294 0"/>
          <Point WireName="8:J4_f4" Position="471.315 376.024 0"/>
          <Point WireName="9:K4_k4" Position="194.377 349.72 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="493.647 238.492 0 1" PositionInProbeFrame="29.1564 8.25113 1.64925 1"/>
          <MiddleWire PositionInImageFrame="300.661 292.711 0 1" PositionInProbeFrame="32.7425 23.6339 0.696485 1"/>
          <MiddleWire PositionInImageFrame="471.315 376.024 0 1" PositionInProbeFrame="39.0172 10.458 2.3838 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.41266"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.64811"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="2.0593"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-1.75649 5.3541"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-13.3153 3.89348"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-2.28894 0.944825"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="0.0918928 4.70318"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="18.5419 6.28942"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="1.4073 1.17985"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="0.0564259 1.55057"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-13.3773 5.40941"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-1.14161 1.00652"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="435.575" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="435.575398"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="128" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="583.691 247.108 0"/>
          <Point WireName="2:I2_f2" Position="491.881 239.636 0"/>
          <Point WireName="3:J2_j2" Position="264.631 217.765 0"/>
          <Point WireName="4:E3_e3" Position="581.977 315.141 0"/>
          <Point WireName="5:F3_j3" Position="301.873 293.868 0"/>
          <Point WireName="6:K3_k3" Position="200.12 282.172 0"/>
          <Point WireName="7:E4_e4" Position="577.653 380.817 0"/>
          <Point WireName="8:J4_f4" Position="468.964 377.151 0"/>
          <Point WireName="9:K4_k4" Position="193.273 351.403 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="491.881 239.636 0 1" PositionInProbeFrame="29.2044 8.31112 1.71349 1"/>
          <MiddleWire PositionInImageFrame="301.873 293.868 0 1" PositionInProbeFrame="32.8161 23.4908 0.92791 1"/>
          <MiddleWire PositionInImageFrame="468.964 377.151 0 1" PositionInProbeFrame="39.0636 10.5563 2.47402 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.48715"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.85404"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="2.16308"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-3.07727 5.79814"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-14.7177 4.38816"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-2.73466 0.607282"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-0.828854 5.27036"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="19.0366 6.67967"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="0.597613 1.2829"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-1.18944 2.38556"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-15.1779 5.88058"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-2.28576 1.953"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="435.654" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="435.654372"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="129" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="583.376 248.232 0"/>
          <Point WireName="2:I2_f2" Position="490.19 240.506 0"/>
          <Point WireName="3:J2_j2" Position="264.998 218.288 0"/>
          <Point WireName="4:E3_e3" Position="581.568 316.286 0"/>
          <Point WireName="5:F3_j3" Position="302.991 294.211 0"/>
          <Point WireName="6:K3_k3" Position="199.566 282.41 0"/>
          <Point WireName="7:E4_e4" Position="576.897 381.61 0"/>
          <Point WireName="8:J4_f4" Position="467.284 377.979 0"/>
          <Point WireName="9:K4_k4" Position="193.495 351.679 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="490.19 240.506 0 1" PositionInProbeFrame="29.4111 8.53651 1.63541 1"/>
          <MiddleWire PositionInImageFrame="302.991 294.211 0 1" PositionInProbeFrame="33.0412 23.4622 0.755431 1"/>
          <MiddleWire PositionInImageFrame="467.284 377.979 0 1" PositionInProbeFrame="39.2718 10.7446 2.22295 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.39862"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.65733"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.89507"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-2.14304 3.93539"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-13.2299 2.45106"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-1.15478 -1.7284"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="0.0383862 3.39915"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="18.4118 3.89974"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="1.27724 -1.34154"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-0.641758 0.132592"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-12.7984 3.91048"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-0.803544 -0.662876"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="435.734" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="435.733640"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="130" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="584.094 248.32 0"/>
          <Point WireName="2:I2_f2" Position="488.565 241.137 0"/>
          <Point WireName="3:J2_j2" Position="265.144 219.951 0"/>
          <Point WireName="4:E3_e3" Position="581.271 316.691 0"/>
          <Point WireName="5:F3_j3" Position="304.8 295.584 0"/>
          <Point WireName="6:K3_k3" Position="198.895 283.884 0"/>
          <Point WireName="7:E4_e4" Position="577.563 381.707 0"/>
          <Point WireName="8:J4_f4" Position="466.087 378.636 0"/>
          <Point WireName="9:K4_k4" Position="193.499 353.294 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="488.565 241.137 0 1" PositionInProbeFrame="29.5997 8.90959 1.55152 1"/>
          <MiddleWire PositionInImageFrame="304.8 295.584 0 1" PositionInProbeFrame="33.2541 23.4772 0.584834 1"/>
          <MiddleWire PositionInImageFrame="466.087 378.636 0 1" PositionInProbeFrame="39.46 11.0721 1.92437 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.32794"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.47332"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.60563"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="1.14133 1.15672"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-9.82255 0.4568"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="1.52622 -2.72813"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="2.34782 0.910768"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="19.1181 2.28722"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.17329 -2.51552"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="2.66868 -2.69101"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-7.90731 1.97469"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="1.80612 -1.72274"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="435.811" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="435.810910"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="131" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="583.571 248.4 0"/>
          <Point WireName="2:I2_f2" Position="488.046 241.179 0"/>
          <Point WireName="3:J2_j2" Position="265.471 220.597 0"/>
          <Point WireName="4:E3_e3" Position="580.044 317.304 0"/>
          <Point WireName="5:F3_j3" Position="307.983 296.014 0"/>
          <Point WireName="6:K3_k3" Position="199.059 284.896 0"/>
          <Point WireName="7:E4_e4" Position="577.841 381.943 0"/>
          <Point WireName="8:J4_f4" Position="464.613 378.207 0"/>
          <Point WireName="9:K4_k4" Position="193.679 354.058 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="488.046 241.179 0 1" PositionInProbeFrame="29.59 9.02047 1.42611 1"/>
          <MiddleWire PositionInImageFrame="307.983 296.014 0 1" PositionInProbeFrame="33.2806 23.335 0.927824 1"/>
          <MiddleWire PositionInImageFrame="464.613 378.207 0 1" PositionInProbeFrame="39.4455 11.3135 1.99651 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.21607"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.7968"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.71597"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="1.8479 1.27819"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-8.33239 0.623373"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="3.05991 -1.95801"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="2.37179 1.55464"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="22.292 2.72905"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="4.56039 -1.37231"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="4.21964 -2.43447"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-6.99939 1.67865"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="3.23066 -0.83857"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="435.887" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="435.887389"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="132" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="583.428 249.326 0"/>
          <Point WireName="2:I2_f2" Position="486.047 242.164 0"/>
          <Point WireName="3:J2_j2" Position="265.619 221.765 0"/>
          <Point WireName="4:E3_e3" Position="579.253 318.798 0"/>
          <Point WireName="5:F3_j3" Position="309.281 297.431 0"/>
          <Point WireName="6:K3_k3" Position="198.757 286.64 0"/>
          <Point WireName="7:E4_e4" Position="577.136 383.282 0"/>
          <Point WireName="8:J4_f4" Position="461.943 379.188 0"/>
          <Point WireName="9:K4_k4" Position="193.232 355.037 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="486.047 242.164 0 1" PositionInProbeFrame="29.5973 9.1821 1.70225 1"/>
          <MiddleWire PositionInImageFrame="309.281 297.431 0 1" PositionInProbeFrame="33.3103 23.2029 1.07862 1"/>
          <MiddleWire PositionInImageFrame="461.943 379.188 0 1" PositionInProbeFrame="39.4502 11.477 2.17515 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.50031"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.91721"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.90024"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="1.59765 2.03799"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-9.87129 1.4979"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="3.09439 -0.91186"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.47986 2.87178"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="22.6358 3.94425"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="4.1498 0.2468"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="3.41902 -1.28186"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-8.94749 2.54942"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="2.68247 0.00652654"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="435.962" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="435.961517"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="133" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="582.158 250.514 0"/>
          <Point WireName="2:I2_f2" Position="483.857 243.155 0"/>
          <Point WireName="3:J2_j2" Position="264.407 223.467 0"/>
          <Point WireName="4:E3_e3" Position="579.402 319.09 0"/>
          <Point WireName="5:F3_j3" Position="309.48 298.692 0"/>
          <Point WireName="6:K3_k3" Position="198.551 288.424 0"/>
          <Point WireName="7:E4_e4" Position="576.202 384.14 0"/>
          <Point WireName="8:J4_f4" Position="458.699 379.952 0"/>
          <Point WireName="9:K4_k4" Position="192.649 355.498 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="483.857 243.155 0 1" PositionInProbeFrame="29.6996 9.32731 1.75278 1"/>
          <MiddleWire PositionInImageFrame="309.48 298.692 0 1" PositionInProbeFrame="33.4141 23.241 0.969269 1"/>
          <MiddleWire PositionInImageFrame="458.699 379.952 0 1" PositionInProbeFrame="39.5471 11.747 2.38069 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.55577"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.80339"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="2.12107"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="1.12824 1.73338"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-10.5497 1.0786"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="2.66961 -0.599067"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="2.44804 1.65967"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="22.5696 3.7127"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="4.74848 0.651793"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="3.32388 -1.93926"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-10.3378 1.9111"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="2.92219 -0.92364"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="436.035" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="436.035306"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="134" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="582.509 252.133 0"/>
          <Point WireName="2:I2_f2" Position="482.341 244.952 0"/>
          <Point WireName="3:J2_j2" Position="265.101 224.72 0"/>
          <Point WireName="4:E3_e3" Position="580.106 320.466 0"/>
          <Point WireName="5:F3_j3" Position="311.412 299.899 0"/>
          <Point WireName="6:K3_k3" Position="199.028 289.016 0"/>
          <Point WireName="7:E4_e4" Position="576.167 385.303 0"/>
          <Point WireName="8:J4_f4" Position="456.861 381.215 0"/>
          <Point WireName="9:K4_k4" Position="192.69 355.424 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="482.341 244.952 0 1" PositionInProbeFrame="29.8311 9.49907 1.76953 1"/>
          <MiddleWire PositionInImageFrame="311.412 299.899 0 1" PositionInProbeFrame="33.5688 23.1364 0.799677 1"/>
          <MiddleWire PositionInImageFrame="456.861 381.215 0 1" PositionInProbeFrame="39.6779 11.8944 2.25315 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.5743"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.61533"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.99722"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="1.63341 1.43385"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-10.0547 1.08021"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="3.50846 -1.34027"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="3.29411 1.09834"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="21.8834 2.7003"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="5.35669 -0.785092"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="3.41923 -2.73374"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-9.47136 1.39024"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="3.08239 -3.04594"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="436.117" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="436.117183"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="135" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="583.162 252.19 0"/>
          <Point WireName="2:I2_f2" Position="481.337 245.105 0"/>
          <Point WireName="3:J2_j2" Position="264.98 225.642 0"/>
          <Point WireName="4:E3_e3" Position="580.443 320.165 0"/>
          <Point WireName="5:F3_j3" Position="313.092 301.505 0"/>
          <Point WireName="6:K3_k3" Position="198.544 290.846 0"/>
          <Point WireName="7:E4_e4" Position="576.637 384.939 0"/>
          <Point WireName="8:J4_f4" Position="455.115 381.266 0"/>
          <Point WireName="9:K4_k4" Position="192.259 356.904 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="481.337 245.105 0 1" PositionInProbeFrame="29.8302 9.68667 1.78886 1"/>
          <MiddleWire PositionInImageFrame="313.092 301.505 0 1" PositionInProbeFrame="33.5958 23.0603 0.819577 1"/>
          <MiddleWire PositionInImageFrame="455.115 381.266 0 1" PositionInProbeFrame="39.6749 12.1206 2.25954 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.61703"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.61853"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="2.03634"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="3.20766 1.43098"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-8.91064 1.25159"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="4.29359 -0.54043"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="4.54585 0.716925"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="22.5741 4.02545"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="5.76849 0.890921"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="4.79724 -3.19734"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-8.56529 1.45545"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="3.54177 -1.73947"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="436.19" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="436.189991"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="136" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="583.494 253.462 0"/>
          <Point WireName="2:I2_f2" Position="480.482 245.821 0"/>
          <Point WireName="3:J2_j2" Position="263.766 226.006 0"/>
          <Point WireName="4:E3_e3" Position="579.793 321.328 0"/>
          <Point WireName="5:F3_j3" Position="312.72 302.275 0"/>
          <Point WireName="6:K3_k3" Position="197.262 291.472 0"/>
          <Point WireName="7:E4_e4" Position="576.095 385.979 0"/>
          <Point WireName="8:J4_f4" Position="453.701 381.917 0"/>
          <Point WireName="9:K4_k4" Position="190.424 358.219 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="480.482 245.821 0 1" PositionInProbeFrame="29.8704 9.59968 1.76208 1"/>
          <MiddleWire PositionInImageFrame="312.72 302.275 0 1" PositionInProbeFrame="33.6491 22.858 0.747832 1"/>
          <MiddleWire PositionInImageFrame="453.701 381.917 0 1" PositionInProbeFrame="39.7158 12.0083 2.14917 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.5701"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.50239"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.89584"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="1.70462 2.17605"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-10.7112 1.48334"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="1.23271 -0.793776"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="2.04975 1.33866"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="18.9561 4.06645"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="2.62679 0.866873"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="2.39854 -2.71325"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-10.5734 1.61735"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-0.164482 -1.08942"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="436.261" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="436.261075"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="137" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="582.385 254.389 0"/>
          <Point WireName="2:I2_f2" Position="478.944 246.47 0"/>
          <Point WireName="3:J2_j2" Position="262.759 227.587 0"/>
          <Point WireName="4:E3_e3" Position="578.202 322.091 0"/>
          <Point WireName="5:F3_j3" Position="313.62 303.465 0"/>
          <Point WireName="6:K3_k3" Position="197.069 292.429 0"/>
          <Point WireName="7:E4_e4" Position="575.124 386.989 0"/>
          <Point WireName="8:J4_f4" Position="451.637 382.783 0"/>
          <Point WireName="9:K4_k4" Position="189.837 359.793 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="478.944 246.47 0 1" PositionInProbeFrame="29.9751 9.71535 1.5744 1"/>
          <MiddleWire PositionInImageFrame="313.62 303.465 0 1" PositionInProbeFrame="33.779 22.8216 0.685198 1"/>
          <MiddleWire PositionInImageFrame="451.637 382.783 0 1" PositionInProbeFrame="39.8203 12.1812 2.02578 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.38882"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.4241"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.78222"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="1.66377 1.60295"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-9.80768 0.700234"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="1.2844 -0.844423"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.50766 0.580522"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="18.8026 3.45775"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.47014 0.143763"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="2.45708 -3.24685"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-9.66345 1.04317"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="0.265304 -1.21767"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="436.34" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="436.339829"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="138" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="582.364 255.122 0"/>
          <Point WireName="2:I2_f2" Position="478.023 246.511 0"/>
          <Point WireName="3:J2_j2" Position="262.617 227.442 0"/>
          <Point WireName="4:E3_e3" Position="578.037 323.002 0"/>
          <Point WireName="5:F3_j3" Position="314.114 303.696 0"/>
          <Point WireName="6:K3_k3" Position="196.935 292.192 0"/>
          <Point WireName="7:E4_e4" Position="573.909 388.284 0"/>
          <Point WireName="8:J4_f4" Position="450.411 383.191 0"/>
          <Point WireName="9:K4_k4" Position="189.951 359.628 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="478.023 246.511 0 1" PositionInProbeFrame="30.0015 9.72216 1.40125 1"/>
          <MiddleWire PositionInImageFrame="314.114 303.696 0 1" PositionInProbeFrame="33.817 22.7008 0.418451 1"/>
          <MiddleWire PositionInImageFrame="450.411 383.191 0 1" PositionInProbeFrame="39.8473 12.1414 1.7199 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.21727"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.14117"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.47132"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="0.961201 1.8901"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-9.70988 0.404034"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="0.449853 -1.50714"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="0.651688 1.02481"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="16.0676 2.9665"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="2.63247 -0.646041"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="0.540418 -2.43834"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-9.21909 1.12013"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-0.333661 -1.95541"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="436.417" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="436.417069"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="139" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="582.202 254.897 0"/>
          <Point WireName="2:I2_f2" Position="477.143 246.424 0"/>
          <Point WireName="3:J2_j2" Position="262.848 228.092 0"/>
          <Point WireName="4:E3_e3" Position="577.852 323.178 0"/>
          <Point WireName="5:F3_j3" Position="314.772 304.422 0"/>
          <Point WireName="6:K3_k3" Position="196.98 292.565 0"/>
          <Point WireName="7:E4_e4" Position="572.872 388.632 0"/>
          <Point WireName="8:J4_f4" Position="449.086 383.542 0"/>
          <Point WireName="9:K4_k4" Position="190.606 360.103 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="477.143 246.424 0 1" PositionInProbeFrame="29.9216 9.73264 1.34328 1"/>
          <MiddleWire PositionInImageFrame="314.772 304.422 0 1" PositionInProbeFrame="33.7507 22.5819 0.283277 1"/>
          <MiddleWire PositionInImageFrame="449.086 383.542 0 1" PositionInProbeFrame="39.7674 12.1422 1.59723 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.1647"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.99325"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.36361"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="0.135982 2.75231"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-10.1925 1.4499"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="0.00878275 0.111224"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-0.213537 2.26799"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="14.4063 4.53267"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="1.98706 0.651563"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-1.19373 -1.04294"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-9.72382 2.59136"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-0.386384 -0.575386"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="436.496" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="436.495731"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="140" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="582.597 255.143 0"/>
          <Point WireName="2:I2_f2" Position="477.086 246.378 0"/>
          <Point WireName="3:J2_j2" Position="262.397 228.693 0"/>
          <Point WireName="4:E3_e3" Position="578.776 323.501 0"/>
          <Point WireName="5:F3_j3" Position="315.012 305.31 0"/>
          <Point WireName="6:K3_k3" Position="196.536 292.775 0"/>
          <Point WireName="7:E4_e4" Position="573.058 388.98 0"/>
          <Point WireName="8:J4_f4" Position="447.735 384.094 0"/>
          <Point WireName="9:K4_k4" Position="190.325 360.27 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="477.086 246.378 0 1" PositionInProbeFrame="30.0254 9.81313 1.0957 1"/>
          <MiddleWire PositionInImageFrame="315.012 305.31 0 1" PositionInProbeFrame="33.8658 22.6185 0.0148387 1"/>
          <MiddleWire PositionInImageFrame="447.735 384.094 0 1" PositionInProbeFrame="39.8724 12.3182 1.48629 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.92506"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.72056"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.25411"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="1.50222 1.52385"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-7.89692 -0.0188172"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="0.519886 -0.941055"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.65391 1.08348"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="13.4343 3.59546"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="2.47417 -0.861146"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-0.0919286 -2.23629"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-8.14303 1.6882"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="0.23632 -2.16468"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="436.573" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="436.572814"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="141" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="582.759 254.553 0"/>
          <Point WireName="2:I2_f2" Position="478.032 245.59 0"/>
          <Point WireName="3:J2_j2" Position="264.459 229.044 0"/>
          <Point WireName="4:E3_e3" Position="579.288 322.975 0"/>
          <Point WireName="5:F3_j3" Position="318.782 305.735 0"/>
          <Point WireName="6:K3_k3" Position="198.023 293.571 0"/>
          <Point WireName="7:E4_e4" Position="573.881 388.29 0"/>
          <Point WireName="8:J4_f4" Position="448.259 383.552 0"/>
          <Point WireName="9:K4_k4" Position="192.377 361.309 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="478.032 245.59 0 1" PositionInProbeFrame="30.0426 9.77141 0.857703 1"/>
          <MiddleWire PositionInImageFrame="318.782 305.735 0 1" PositionInProbeFrame="33.9205 22.4143 0.202197 1"/>
          <MiddleWire PositionInImageFrame="448.259 383.552 0 1" PositionInProbeFrame="39.8905 12.3506 1.36856 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.69596"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.88223"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.14014"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="1.44326 0.622763"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-6.14269 -1.05445"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="2.35225 -0.945947"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.94043 0.230283"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="15.427 3.53926"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.72533 -0.446255"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="0.500712 -3.27003"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-6.39467 0.896659"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="2.0478 -1.52369"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="436.651" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="436.650586"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="142" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="583.096 255.146 0"/>
          <Point WireName="2:I2_f2" Position="477.385 246.157 0"/>
          <Point WireName="3:J2_j2" Position="264.386 228.483 0"/>
          <Point WireName="4:E3_e3" Position="580.388 323.765 0"/>
          <Point WireName="5:F3_j3" Position="318.66 305.748 0"/>
          <Point WireName="6:K3_k3" Position="197.894 293.011 0"/>
          <Point WireName="7:E4_e4" Position="574.594 389.1 0"/>
          <Point WireName="8:J4_f4" Position="447.337 384.174 0"/>
          <Point WireName="9:K4_k4" Position="192.486 361.025 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="477.385 246.157 0 1" PositionInProbeFrame="30.0471 9.91092 0.854986 1"/>
          <MiddleWire PositionInImageFrame="318.66 305.748 0 1" PositionInProbeFrame="33.9177 22.5016 -0.0373717 1"/>
          <MiddleWire PositionInImageFrame="447.337 384.174 0 1" PositionInProbeFrame="39.8934 12.5413 1.40369 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.7076"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.66811"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.19946"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="2.73363 1.065"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-5.08409 -0.571619"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="3.21987 -1.62547"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="4.00493 0.858632"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="15.1105 3.33198"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="4.54544 -1.1287"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="2.18998 -2.63145"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-5.27889 1.43866"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="3.11696 -1.94008"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="436.729" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="436.729386"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="143" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="582.949 255.446 0"/>
          <Point WireName="2:I2_f2" Position="477.336 246.832 0"/>
          <Point WireName="3:J2_j2" Position="264.299 229.104 0"/>
          <Point WireName="4:E3_e3" Position="580.426 323.936 0"/>
          <Point WireName="5:F3_j3" Position="319.783 306.678 0"/>
          <Point WireName="6:K3_k3" Position="197.507 293.495 0"/>
          <Point WireName="7:E4_e4" Position="574.766 389.266 0"/>
          <Point WireName="8:J4_f4" Position="447.067 384.64 0"/>
          <Point WireName="9:K4_k4" Position="192.29 361.735 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="477.336 246.832 0 1" PositionInProbeFrame="30.062 9.8658 0.690754 1"/>
          <MiddleWire PositionInImageFrame="319.783 306.678 0 1" PositionInProbeFrame="33.9561 22.3707 0.0304718 1"/>
          <MiddleWire PositionInImageFrame="447.067 384.64 0 1" PositionInProbeFrame="39.9098 12.5311 1.29676 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.5297"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.70669"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.08815"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="2.24238 1.12898"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-4.77793 -0.110111"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="2.78065 -1.3365"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="3.68684 0.781487"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="14.7821 3.84948"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.79326 -1.00949"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="1.99415 -2.72719"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-4.91527 1.68221"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="2.54388 -1.60758"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="436.808" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="436.807557"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="144" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="582.824 255.852 0"/>
          <Point WireName="2:I2_f2" Position="477.359 247.037 0"/>
          <Point WireName="3:J2_j2" Position="264.28 229.634 0"/>
          <Point WireName="4:E3_e3" Position="580.955 324.468 0"/>
          <Point WireName="5:F3_j3" Position="319.575 307.04 0"/>
          <Point WireName="6:K3_k3" Position="197.292 294.136 0"/>
          <Point WireName="7:E4_e4" Position="574.995 389.661 0"/>
          <Point WireName="8:J4_f4" Position="447.106 384.938 0"/>
          <Point WireName="9:K4_k4" Position="192.106 362.411 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="477.359 247.037 0 1" PositionInProbeFrame="30.1882 9.8465 0.531821 1"/>
          <MiddleWire PositionInImageFrame="319.575 307.04 0 1" PositionInProbeFrame="34.0805 22.3753 -0.162469 1"/>
          <MiddleWire PositionInImageFrame="447.106 384.938 0 1" PositionInProbeFrame="40.0371 12.5249 1.15552 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.37535"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.50907"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.940357"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="2.05527 -0.265007"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-4.07734 -1.65869"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="2.6899 -2.63663"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="4.15415 -0.498268"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="13.376 2.29088"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.50517 -2.21534"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="2.16142 -4.15568"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-3.89033 0.224343"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="2.28629 -2.78971"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="436.885" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="436.884929"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="145" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="582.679 256.759 0"/>
          <Point WireName="2:I2_f2" Position="477.686 247.817 0"/>
          <Point WireName="3:J2_j2" Position="265.013 230.799 0"/>
          <Point WireName="4:E3_e3" Position="580.547 325.313 0"/>
          <Point WireName="5:F3_j3" Position="319.506 307.989 0"/>
          <Point WireName="6:K3_k3" Position="198.233 295.111 0"/>
          <Point WireName="7:E4_e4" Position="574.795 390.486 0"/>
          <Point WireName="8:J4_f4" Position="447.804 385.852 0"/>
          <Point WireName="9:K4_k4" Position="192.807 363.409 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="477.686 247.817 0 1" PositionInProbeFrame="30.1836 9.89862 0.315639 1"/>
          <MiddleWire PositionInImageFrame="319.506 307.989 0 1" PositionInProbeFrame="34.0727 22.4781 -0.459327 1"/>
          <MiddleWire PositionInImageFrame="447.804 385.852 0 1" PositionInProbeFrame="40.0347 12.5354 0.868968 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.17076"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.25452"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.679652"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="2.92883 0.622798"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-1.91488 -0.87373"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="4.4289 -1.61166"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="4.75296 0.312453"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="13.0091 3.00612"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="5.43822 -1.41958"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="2.95581 -3.37921"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-1.02502 1.13069"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="3.96846 -1.98615"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="436.964" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="436.964014"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="146" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="583.653 257.89 0"/>
          <Point WireName="2:I2_f2" Position="478.56 249.04 0"/>
          <Point WireName="3:J2_j2" Position="265.874 232.323 0"/>
          <Point WireName="4:E3_e3" Position="581.274 326.202 0"/>
          <Point WireName="5:F3_j3" Position="320.133 309.164 0"/>
          <Point WireName="6:K3_k3" Position="199.405 296.685 0"/>
          <Point WireName="7:E4_e4" Position="575.41 391.66 0"/>
          <Point WireName="8:J4_f4" Position="448.118 387.114 0"/>
          <Point WireName="9:K4_k4" Position="193.859 364.919 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="478.56 249.04 0 1" PositionInProbeFrame="30.2347 9.73 0.165675 1"/>
          <MiddleWire PositionInImageFrame="320.133 309.164 0 1" PositionInProbeFrame="34.1323 22.3237 -0.731139 1"/>
          <MiddleWire PositionInImageFrame="448.118 387.114 0 1" PositionInProbeFrame="40.0899 12.3903 0.751749 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.976984"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.952499"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.519642"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="1.78462 1.14692"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-2.2786 -0.323479"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="3.15568 -1.10681"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="3.31065 0.568008"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="9.91911 3.08911"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="4.42164 -0.972525"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="1.35115 -2.86445"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-1.61408 1.67059"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="2.78067 -1.62895"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="437.042" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="437.041957"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="147" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="585.172 259.428 0"/>
          <Point WireName="2:I2_f2" Position="479.873 250.557 0"/>
          <Point WireName="3:J2_j2" Position="266.42 232.925 0"/>
          <Point WireName="4:E3_e3" Position="582.363 327.949 0"/>
          <Point WireName="5:F3_j3" Position="320.268 309.862 0"/>
          <Point WireName="6:K3_k3" Position="199.854 297.134 0"/>
          <Point WireName="7:E4_e4" Position="576.73 393.389 0"/>
          <Point WireName="8:J4_f4" Position="449.399 388.562 0"/>
          <Point WireName="9:K4_k4" Position="194.199 365.118 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="479.873 250.557 0 1" PositionInProbeFrame="30.139 9.67197 0.0705972 1"/>
          <MiddleWire PositionInImageFrame="320.268 309.862 0 1" PositionInProbeFrame="34.0348 22.3099 -0.893841 1"/>
          <MiddleWire PositionInImageFrame="449.399 388.562 0 1" PositionInProbeFrame="39.9961 12.3131 0.628805 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.888212"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.840009"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.49393"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="2.8239 4.02047"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-1.16904 2.50448"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="3.21941 0.690613"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="3.89989 3.63844"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="9.07674 4.95866"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="4.36767 0.631706"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="2.15203 0.176704"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-0.42459 4.40821"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="2.59813 -0.285875"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="437.121" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="437.120657"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="148" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="585.803 260.142 0"/>
          <Point WireName="2:I2_f2" Position="480.203 251.153 0"/>
          <Point WireName="3:J2_j2" Position="266.761 233.57 0"/>
          <Point WireName="4:E3_e3" Position="581.833 328.631 0"/>
          <Point WireName="5:F3_j3" Position="320.39 310.432 0"/>
          <Point WireName="6:K3_k3" Position="200.511 297.728 0"/>
          <Point WireName="7:E4_e4" Position="575.999 394.145 0"/>
          <Point WireName="8:J4_f4" Position="450.102 389.121 0"/>
          <Point WireName="9:K4_k4" Position="194.737 365.647 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="480.203 251.153 0 1" PositionInProbeFrame="30.2841 9.68449 -0.0198849 1"/>
          <MiddleWire PositionInImageFrame="320.39 310.432 0 1" PositionInProbeFrame="34.1712 22.3153 -1.04763 1"/>
          <MiddleWire PositionInImageFrame="450.102 389.121 0 1" PositionInProbeFrame="40.1389 12.2183 0.343739 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.796825"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.685077"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.259845"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="3.447 2.60049"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-0.122754 1.07152"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="3.55041 -0.637568"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="3.38566 2.18839"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="8.2529 3.46055"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="5.03796 -0.713824"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="1.46061 -1.19834"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="1.27291 2.96902"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="3.17373 -1.69504"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="437.198" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="437.197929"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="149" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="586.348 260.544 0"/>
          <Point WireName="2:I2_f2" Position="480.459 251.489 0"/>
          <Point WireName="3:J2_j2" Position="266.492 233.977 0"/>
          <Point WireName="4:E3_e3" Position="581.899 329.075 0"/>
          <Point WireName="5:F3_j3" Position="319.8 310.615 0"/>
          <Point WireName="6:K3_k3" Position="200.579 297.969 0"/>
          <Point WireName="7:E4_e4" Position="576.405 394.297 0"/>
          <Point WireName="8:J4_f4" Position="450.577 389.259 0"/>
          <Point WireName="9:K4_k4" Position="194.871 365.876 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="480.459 251.489 0 1" PositionInProbeFrame="30.2933 9.71011 0.0658106 1"/>
          <MiddleWire PositionInImageFrame="319.8 310.615 0 1" PositionInProbeFrame="34.1665 22.3835 -1.07204 1"/>
          <MiddleWire PositionInImageFrame="450.577 389.259 0 1" PositionInProbeFrame="40.1471 12.2308 0.401661 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.889381"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.686665"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.301554"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="4.20754 2.88675"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-0.0382523 1.30054"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="3.49386 -0.230135"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="3.68751 2.51954"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="8.45314 3.66846"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="5.33778 -0.446792"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="2.12335 -1.15713"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="1.48301 3.00329"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="3.55814 -1.43809"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="437.276" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="437.276171"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="150" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="586.775 260.657 0"/>
          <Point WireName="2:I2_f2" Position="481.165 251.346 0"/>
          <Point WireName="3:J2_j2" Position="267.048 233.799 0"/>
          <Point WireName="4:E3_e3" Position="582.285 329.026 0"/>
          <Point WireName="5:F3_j3" Position="320.211 310.393 0"/>
          <Point WireName="6:K3_k3" Position="201.752 298.048 0"/>
          <Point WireName="7:E4_e4" Position="576.984 394.292 0"/>
          <Point WireName="8:J4_f4" Position="451.368 389.167 0"/>
          <Point WireName="9:K4_k4" Position="195.763 365.844 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="481.165 251.346 0 1" PositionInProbeFrame="30.3138 9.68774 -0.00307041 1"/>
          <MiddleWire PositionInImageFrame="320.211 310.393 0 1" PositionInProbeFrame="34.1753 22.4179 -1.18615 1"/>
          <MiddleWire PositionInImageFrame="451.368 389.167 0 1" PositionInProbeFrame="40.1673 12.223 0.359549 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.836468"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.642628"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.311416"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="4.63173 2.6532"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="0.790461 0.858175"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="4.03596 -0.634171"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="4.09549 2.12385"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="8.68144 3.18669"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="6.52004 -0.568577"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="2.74761 -1.50895"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="2.49467 2.62631"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="4.48425 -1.67153"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="437.355" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="437.355386"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="151" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="587.722 260.923 0"/>
          <Point WireName="2:I2_f2" Position="482.155 252.418 0"/>
          <Point WireName="3:J2_j2" Position="267.988 234.979 0"/>
          <Point WireName="4:E3_e3" Position="583.156 329.12 0"/>
          <Point WireName="5:F3_j3" Position="321.062 311.27 0"/>
          <Point WireName="6:K3_k3" Position="202.289 299.234 0"/>
          <Point WireName="7:E4_e4" Position="577.315 394.943 0"/>
          <Point WireName="8:J4_f4" Position="453.093 389.773 0"/>
          <Point WireName="9:K4_k4" Position="196.681 367.058 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="482.155 252.418 0 1" PositionInProbeFrame="30.3715 9.58359 0.0629558 1"/>
          <MiddleWire PositionInImageFrame="321.062 311.27 0 1" PositionInProbeFrame="34.2326 22.3085 -1.08399 1"/>
          <MiddleWire PositionInImageFrame="453.093 389.773 0 1" PositionInProbeFrame="40.2242 12.0228 0.259063 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.865909"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.672686"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.265594"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="4.24796 2.17526"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="0.133368 1.1916"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="3.62433 -0.110126"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="3.66279 1.47048"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="8.54563 3.41409"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="5.72911 -0.0244268"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="1.80272 -1.60719"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="2.56059 2.489"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="4.10184 -1.10219"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="437.433" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="437.433257"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="152" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="588.757 261.984 0"/>
          <Point WireName="2:I2_f2" Position="483.163 253.399 0"/>
          <Point WireName="3:J2_j2" Position="268.761 235.693 0"/>
          <Point WireName="4:E3_e3" Position="584.14 329.997 0"/>
          <Point WireName="5:F3_j3" Position="321.533 311.977 0"/>
          <Point WireName="6:K3_k3" Position="203.535 299.918 0"/>
          <Point WireName="7:E4_e4" Position="577.858 396.009 0"/>
          <Point WireName="8:J4_f4" Position="454.545 390.702 0"/>
          <Point WireName="9:K4_k4" Position="197.857 367.723 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="483.163 253.399 0 1" PositionInProbeFrame="30.513 9.5858 0.0150453 1"/>
          <MiddleWire PositionInImageFrame="321.533 311.977 0 1" PositionInProbeFrame="34.3627 22.3606 -1.24781 1"/>
          <MiddleWire PositionInImageFrame="454.545 390.702 0 1" PositionInProbeFrame="40.3652 11.9676 0.111828 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.842875"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.605424"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.356374"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="5.36437 1.25199"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="1.46853 0.213527"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="4.46098 -1.36136"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="4.74444 0.361333"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="8.64248 2.11653"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="7.05085 -1.30438"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="2.45984 -2.53066"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="4.48824 1.46256"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="5.37083 -2.40435"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="437.511" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="437.510929"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="153" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="590.254 262.492 0"/>
          <Point WireName="2:I2_f2" Position="484.727 253.935 0"/>
          <Point WireName="3:J2_j2" Position="270.439 236.467 0"/>
          <Point WireName="4:E3_e3" Position="585.543 330.364 0"/>
          <Point WireName="5:F3_j3" Position="323.37 312.767 0"/>
          <Point WireName="6:K3_k3" Position="205.561 300.54 0"/>
          <Point WireName="7:E4_e4" Position="579.954 396.399 0"/>
          <Point WireName="8:J4_f4" Position="456.101 391.411 0"/>
          <Point WireName="9:K4_k4" Position="200.131 368.436 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="484.727 253.935 0 1" PositionInProbeFrame="30.5464 9.50393 0.128381 1"/>
          <MiddleWire PositionInImageFrame="323.37 312.767 0 1" PositionInProbeFrame="34.3919 22.2784 -1.13794 1"/>
          <MiddleWire PositionInImageFrame="456.101 391.411 0 1" PositionInProbeFrame="40.3981 11.9433 0.313296 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="0.94334"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.706327"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.35556"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="5.69183 1.36354"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="1.38427 0.352045"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="4.95443 -0.875163"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="5.00486 0.332364"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="9.93799 2.64743"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="7.91689 -0.947322"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="3.43972 -2.53484"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="4.30126 1.77432"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="6.51099 -1.95366"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="437.59" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="437.589729"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="154" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="591.858 262.867 0"/>
          <Point WireName="2:I2_f2" Position="486.487 254.207 0"/>
          <Point WireName="3:J2_j2" Position="273.192 236.784 0"/>
          <Point WireName="4:E3_e3" Position="587.15 330.82 0"/>
          <Point WireName="5:F3_j3" Position="326.691 313.282 0"/>
          <Point WireName="6:K3_k3" Position="208.227 301.09 0"/>
          <Point WireName="7:E4_e4" Position="581.685 396.946 0"/>
          <Point WireName="8:J4_f4" Position="457.949 391.745 0"/>
          <Point WireName="9:K4_k4" Position="202.959 369.148 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="486.487 254.207 0 1" PositionInProbeFrame="30.5571 9.55183 0.266083 1"/>
          <MiddleWire PositionInImageFrame="326.691 313.282 0 1" PositionInProbeFrame="34.4122 22.2415 -0.888306 1"/>
          <MiddleWire PositionInImageFrame="457.949 391.745 0 1" PositionInProbeFrame="40.4074 11.9959 0.442918 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.14547"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.00961"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.540492"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="7.5321 1.61851"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="2.93871 0.507595"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="7.93518 -0.564229"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="6.87159 0.67152"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="14.1105 3.1861"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="10.8318 -0.378325"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="5.45412 -2.10332"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="5.84356 1.99406"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="9.6112 -1.22027"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="437.668" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="437.667886"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="155" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="594.931 262.928 0"/>
          <Point WireName="2:I2_f2" Position="489.757 254.373 0"/>
          <Point WireName="3:J2_j2" Position="277.218 237.215 0"/>
          <Point WireName="4:E3_e3" Position="590.743 331.166 0"/>
          <Point WireName="5:F3_j3" Position="333.094 314.397 0"/>
          <Point WireName="6:K3_k3" Position="212.768 301.664 0"/>
          <Point WireName="7:E4_e4" Position="584.796 397.107 0"/>
          <Point WireName="8:J4_f4" Position="460.832 392.423 0"/>
          <Point WireName="9:K4_k4" Position="208.031 369.927 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="489.757 254.373 0 1" PositionInProbeFrame="30.571 9.55829 0.282769 1"/>
          <MiddleWire PositionInImageFrame="333.094 314.397 0 1" PositionInProbeFrame="34.4578 22.0929 -0.539198 1"/>
          <MiddleWire PositionInImageFrame="460.832 392.423 0 1" PositionInProbeFrame="40.4212 12.0707 0.566579 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.30637"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.45735"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.846786"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="10.5437 1.48535"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="6.19193 0.485235"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="11.8961 -0.317338"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="10.4087 0.82339"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="20.3739 4.10923"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="15.3119 0.0147539"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="8.51427 -2.13453"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="8.73195 2.48775"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="14.6277 -0.62179"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="437.746" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="437.746357"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="156" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="598.813 262.301 0"/>
          <Point WireName="2:I2_f2" Position="492.448 254.201 0"/>
          <Point WireName="3:J2_j2" Position="278.765 238.227 0"/>
          <Point WireName="4:E3_e3" Position="595.157 330.592 0"/>
          <Point WireName="5:F3_j3" Position="336.686 315.551 0"/>
          <Point WireName="6:K3_k3" Position="214.96 302.874 0"/>
          <Point WireName="7:E4_e4" Position="589.18 396.261 0"/>
          <Point WireName="8:J4_f4" Position="463.266 392.514 0"/>
          <Point WireName="9:K4_k4" Position="209.851 371.118 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="492.448 254.201 0 1" PositionInProbeFrame="30.6629 9.49347 0.392967 1"/>
          <MiddleWire PositionInImageFrame="336.686 315.551 0 1" PositionInProbeFrame="34.5611 21.941 -0.407209 1"/>
          <MiddleWire PositionInImageFrame="463.266 392.514 0 1" PositionInProbeFrame="40.5128 12.0671 0.761369 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.47329"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.60652"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.05026"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="13.0247 -0.326481"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="7.47194 -0.895866"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="12.0367 -0.56592"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="13.4152 -0.93313"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="22.507 4.01287"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="16.0903 -0.0512973"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="11.4846 -4.16279"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="9.74189 1.36626"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="15.0278 -0.704851"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="437.824" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="437.823886"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="157" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="599.197 262.922 0"/>
          <Point WireName="2:I2_f2" Position="493.212 254.612 0"/>
          <Point WireName="3:J2_j2" Position="278.826 239.127 0"/>
          <Point WireName="4:E3_e3" Position="596.649 331.402 0"/>
          <Point WireName="5:F3_j3" Position="338.709 315.666 0"/>
          <Point WireName="6:K3_k3" Position="214.9 303.279 0"/>
          <Point WireName="7:E4_e4" Position="591.209 396.887 0"/>
          <Point WireName="8:J4_f4" Position="463.514 392.768 0"/>
          <Point WireName="9:K4_k4" Position="209.995 371.262 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="493.212 254.612 0 1" PositionInProbeFrame="30.7153 9.45049 0.3033 1"/>
          <MiddleWire PositionInImageFrame="338.709 315.666 0 1" PositionInProbeFrame="34.6417 21.8391 -0.161177 1"/>
          <MiddleWire PositionInImageFrame="463.514 392.768 0 1" PositionInProbeFrame="40.5677 12.1708 0.939513 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.42014"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.78716"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.2212"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="13.3858 -0.404829"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="8.2296 -1.22536"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="12.0708 -0.49938"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="14.8715 -0.821608"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="24.3876 3.31053"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="15.9884 -0.504028"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="13.4652 -4.23173"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="9.95796 0.873679"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="15.117 -1.41705"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="437.902" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="437.901900"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="158" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="598.6 263.934 0"/>
          <Point WireName="2:I2_f2" Position="492.335 256.139 0"/>
          <Point WireName="3:J2_j2" Position="279.193 241.01 0"/>
          <Point WireName="4:E3_e3" Position="597.16 332.327 0"/>
          <Point WireName="5:F3_j3" Position="340.379 316.941 0"/>
          <Point WireName="6:K3_k3" Position="214.611 304.443 0"/>
          <Point WireName="7:E4_e4" Position="591.01 397.834 0"/>
          <Point WireName="8:J4_f4" Position="462.949 393.81 0"/>
          <Point WireName="9:K4_k4" Position="209.785 372.845 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="492.335 256.139 0 1" PositionInProbeFrame="30.7296 9.4181 0.552517 1"/>
          <MiddleWire PositionInImageFrame="340.379 316.941 0 1" PositionInProbeFrame="34.683 21.6401 0.236043 1"/>
          <MiddleWire PositionInImageFrame="462.949 393.81 0 1" PositionInProbeFrame="40.5813 12.1149 1.1262 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.51144"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.01574"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.22156"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="11.5173 0.586402"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="5.50386 0.199491"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="11.16 1.23962"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="14.0984 0.0824455"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="25.4767 4.51159"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="14.4095 0.490182"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="11.9698 -3.30808"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="7.34725 1.78956"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="13.6039 -0.00526032"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="437.98" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="437.980314"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="159" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="598.032 264.626 0"/>
          <Point WireName="2:I2_f2" Position="491.017 256.809 0"/>
          <Point WireName="3:J2_j2" Position="277.667 242.095 0"/>
          <Point WireName="4:E3_e3" Position="597.142 332.777 0"/>
          <Point WireName="5:F3_j3" Position="340.931 317.999 0"/>
          <Point WireName="6:K3_k3" Position="213.047 305.71 0"/>
          <Point WireName="7:E4_e4" Position="590.707 398.478 0"/>
          <Point WireName="8:J4_f4" Position="461.279 394.205 0"/>
          <Point WireName="9:K4_k4" Position="208.88 374.46 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="491.017 256.809 0 1" PositionInProbeFrame="30.7709 9.26825 0.541369 1"/>
          <MiddleWire PositionInImageFrame="340.931 317.999 0 1" PositionInProbeFrame="34.7587 21.3414 0.369867 1"/>
          <MiddleWire PositionInImageFrame="461.279 394.205 0 1" PositionInProbeFrame="40.6249 12.0231 1.19675 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.35341"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.97059"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.09457"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="8.57191 0.837752"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="2.39768 0.356103"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="7.25356 1.51362"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="11.6546 0.0802688"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="22.5904 4.73447"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="10.4164 0.861254"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="9.19261 -3.12732"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="4.04975 1.64013"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="10.2231 0.702801"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="438.058" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="438.057900"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="160" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="597.141 265.289 0"/>
          <Point WireName="2:I2_f2" Position="489.125 257.571 0"/>
          <Point WireName="3:J2_j2" Position="276.639 242.843 0"/>
          <Point WireName="4:E3_e3" Position="596.923 333.511 0"/>
          <Point WireName="5:F3_j3" Position="341.001 318.82 0"/>
          <Point WireName="6:K3_k3" Position="212.342 306.722 0"/>
          <Point WireName="7:E4_e4" Position="590.183 399.247 0"/>
          <Point WireName="8:J4_f4" Position="459.764 394.817 0"/>
          <Point WireName="9:K4_k4" Position="208.122 375.809 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="489.125 257.571 0 1" PositionInProbeFrame="30.9517 9.04587 0.709487 1"/>
          <MiddleWire PositionInImageFrame="341.001 318.82 0 1" PositionInProbeFrame="34.9783 20.9774 0.372542 1"/>
          <MiddleWire PositionInImageFrame="459.764 394.817 0 1" PositionInProbeFrame="40.8119 11.771 1.28363 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.36741"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.80244"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="0.937851"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="3.56991 -0.52262"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-3.24444 -1.19256"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="2.10976 -0.747902"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="7.20229 -1.24704"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="17.3541 2.59379"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="5.47098 -1.37085"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="4.31153 -4.45682"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-1.12574 -0.181702"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="5.10008 -1.22986"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="438.135" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="438.135014"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="161" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="596.611 266.515 0"/>
          <Point WireName="2:I2_f2" Position="486.865 258.467 0"/>
          <Point WireName="3:J2_j2" Position="275.627 243.375 0"/>
          <Point WireName="4:E3_e3" Position="595.843 334.389 0"/>
          <Point WireName="5:F3_j3" Position="340.862 319.839 0"/>
          <Point WireName="6:K3_k3" Position="211.438 308.147 0"/>
          <Point WireName="7:E4_e4" Position="589.067 400.402 0"/>
          <Point WireName="8:J4_f4" Position="455.803 395.651 0"/>
          <Point WireName="9:K4_k4" Position="206.327 377.801 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="486.865 258.467 0 1" PositionInProbeFrame="30.8931 8.96151 0.902467 1"/>
          <MiddleWire PositionInImageFrame="340.862 319.839 0 1" PositionInProbeFrame="34.944 20.6834 0.350472 1"/>
          <MiddleWire PositionInImageFrame="455.803 395.651 0 1" PositionInProbeFrame="40.7555 11.7645 1.54134 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.52028"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.69902"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.12966"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="0.155315 1.77422"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-7.74515 0.642945"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-1.77912 0.300754"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="3.16064 0.682096"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="13.1224 4.12378"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="1.61434 0.439029"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="0.157054 -2.27142"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-7.16013 1.5309"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="0.275757 1.1273"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="438.214" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="438.213671"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="162" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="594.975 267.836 0"/>
          <Point WireName="2:I2_f2" Position="483.449 259.308 0"/>
          <Point WireName="3:J2_j2" Position="275.582 243.639 0"/>
          <Point WireName="4:E3_e3" Position="593.667 335.704 0"/>
          <Point WireName="5:F3_j3" Position="342.094 320.878 0"/>
          <Point WireName="6:K3_k3" Position="210.566 308.904 0"/>
          <Point WireName="7:E4_e4" Position="588.153 402.06 0"/>
          <Point WireName="8:J4_f4" Position="453.001 396.306 0"/>
          <Point WireName="9:K4_k4" Position="205.173 378.606 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="483.449 259.308 0 1" PositionInProbeFrame="30.9001 9.17863 1.34281 1"/>
          <MiddleWire PositionInImageFrame="342.094 320.878 0 1" PositionInProbeFrame="34.9835 20.5123 0.726795 1"/>
          <MiddleWire PositionInImageFrame="453.001 396.306 0 1" PositionInProbeFrame="40.7571 11.9203 1.77885 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.98051"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.04165"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.38377"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-1.58477 3.17843"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-11.1492 1.53066"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-1.92953 0.510097"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="0.864052 2.06947"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="13.9742 5.10446"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="0.620616 1.10432"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-0.894581 -0.550603"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-9.88664 2.20844"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-1.0159 1.83011"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="438.292" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="438.291686"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="163" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="594.162 268.624 0"/>
          <Point WireName="2:I2_f2" Position="481.638 259.762 0"/>
          <Point WireName="3:J2_j2" Position="275.766 244.816 0"/>
          <Point WireName="4:E3_e3" Position="591.954 336.791 0"/>
          <Point WireName="5:F3_j3" Position="342.362 322.106 0"/>
          <Point WireName="6:K3_k3" Position="209.525 310 0"/>
          <Point WireName="7:E4_e4" Position="587.261 402.812 0"/>
          <Point WireName="8:J4_f4" Position="451.088 396.997 0"/>
          <Point WireName="9:K4_k4" Position="204.302 379.469 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="481.638 259.762 0 1" PositionInProbeFrame="30.9198 9.25351 1.37845 1"/>
          <MiddleWire PositionInImageFrame="342.362 322.106 0 1" PositionInProbeFrame="35.0223 20.3542 0.726368 1"/>
          <MiddleWire PositionInImageFrame="451.088 396.997 0 1" PositionInProbeFrame="40.7733 11.954 1.68244 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.02737"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.02211"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.30286"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-2.88933 3.65563"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-12.2747 1.73208"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-2.23963 1.31066"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-1.34655 2.83474"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="12.0465 5.84212"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-0.920423 1.80013"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-2.28809 -0.130411"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-10.6779 2.65062"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-2.39179 2.28209"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="438.369" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="438.369343"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="164" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="594.08 269.613 0"/>
          <Point WireName="2:I2_f2" Position="480.01 260.22 0"/>
          <Point WireName="3:J2_j2" Position="274.965 245.332 0"/>
          <Point WireName="4:E3_e3" Position="590.643 337.524 0"/>
          <Point WireName="5:F3_j3" Position="342.818 323.088 0"/>
          <Point WireName="6:K3_k3" Position="209.512 310.439 0"/>
          <Point WireName="7:E4_e4" Position="586.987 403.905 0"/>
          <Point WireName="8:J4_f4" Position="449.209 397.734 0"/>
          <Point WireName="9:K4_k4" Position="204.711 379.7 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="480.01 260.22 0 1" PositionInProbeFrame="31.0552 9.34568 1.36612 1"/>
          <MiddleWire PositionInImageFrame="342.818 323.088 0 1" PositionInProbeFrame="35.1659 20.2568 0.582717 1"/>
          <MiddleWire PositionInImageFrame="449.209 397.734 0 1" PositionInProbeFrame="40.9068 12.088 1.65952 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.02509"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.85647"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.28277"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-3.17335 2.69889"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-12.7057 0.343529"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-3.25547 -0.104316"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-2.84313 1.59968"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="10.2255 4.72762"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-1.13389 0.288429"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-2.73203 -1.02952"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-10.7331 1.53711"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-2.16808 0.539105"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="438.447" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="438.446657"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="165" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="594.608 269.679 0"/>
          <Point WireName="2:I2_f2" Position="479.493 260.061 0"/>
          <Point WireName="3:J2_j2" Position="274.645 245.595 0"/>
          <Point WireName="4:E3_e3" Position="590.13 337.262 0"/>
          <Point WireName="5:F3_j3" Position="344.689 323.905 0"/>
          <Point WireName="6:K3_k3" Position="209.662 311.219 0"/>
          <Point WireName="7:E4_e4" Position="587.136 403.534 0"/>
          <Point WireName="8:J4_f4" Position="447.342 397.593 0"/>
          <Point WireName="9:K4_k4" Position="205.016 380.178 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="479.493 260.061 0 1" PositionInProbeFrame="31.0476 9.501 1.33647 1"/>
          <MiddleWire PositionInImageFrame="344.689 323.905 0 1" PositionInProbeFrame="35.1832 20.2144 0.709438 1"/>
          <MiddleWire PositionInImageFrame="447.342 397.593 0 1" PositionInProbeFrame="40.8999 12.3632 1.77257 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.00206"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.9669"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.41062"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-1.40479 2.77225"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-11.1758 0.264914"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-2.34351 0.222627"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-2.09884 1.3303"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="12.1504 5.50235"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="0.262815 1.12878"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-1.3084 -1.42232"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-10.1647 1.47506"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-0.598382 1.06293"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="438.525" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="438.524843"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="166" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="594.951 270.188 0"/>
          <Point WireName="2:I2_f2" Position="479.278 260.271 0"/>
          <Point WireName="3:J2_j2" Position="274.7 245.962 0"/>
          <Point WireName="4:E3_e3" Position="590.629 337.457 0"/>
          <Point WireName="5:F3_j3" Position="345.981 324.382 0"/>
          <Point WireName="6:K3_k3" Position="209.76 311.77 0"/>
          <Point WireName="7:E4_e4" Position="587.195 403.908 0"/>
          <Point WireName="8:J4_f4" Position="445.584 397.738 0"/>
          <Point WireName="9:K4_k4" Position="204.351 380.618 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="479.278 260.271 0 1" PositionInProbeFrame="31.1511 9.64344 1.19987 1"/>
          <MiddleWire PositionInImageFrame="345.981 324.382 0 1" PositionInProbeFrame="35.2971 20.2455 0.634242 1"/>
          <MiddleWire PositionInImageFrame="445.584 397.738 0 1" PositionInProbeFrame="41.0045 12.6076 1.75502 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.87839"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.88197"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.41297"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="0.398591 1.67044"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-8.82789 -1.01665"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-0.841473 -0.888466"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-0.106302 -0.10416"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="13.3057 4.34749"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="1.83709 0.208807"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="0.276501 -2.69755"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-8.81853 0.133135"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="0.245691 0.0133646"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="438.604" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="438.603529"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="167" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="594.657 271.335 0"/>
          <Point WireName="2:I2_f2" Position="478.903 261.345 0"/>
          <Point WireName="3:J2_j2" Position="274.786 247.142 0"/>
          <Point WireName="4:E3_e3" Position="590.303 338.39 0"/>
          <Point WireName="5:F3_j3" Position="347.514 325.154 0"/>
          <Point WireName="6:K3_k3" Position="209.938 312.881 0"/>
          <Point WireName="7:E4_e4" Position="586.991 405.022 0"/>
          <Point WireName="8:J4_f4" Position="444.167 398.669 0"/>
          <Point WireName="9:K4_k4" Position="204.58 381.225 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="478.903 261.345 0 1" PositionInProbeFrame="31.2422 9.63759 1.02478 1"/>
          <MiddleWire PositionInImageFrame="347.514 325.154 0 1" PositionInProbeFrame="35.4102 20.1227 0.65172 1"/>
          <MiddleWire PositionInImageFrame="444.167 398.669 0 1" PositionInProbeFrame="41.0986 12.7077 1.72198 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.69524"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.87439"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.38324"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-0.0113583 1.41497"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-8.20688 -1.24954"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-0.878356 -1.05186"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-0.534406 -0.593562"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="13.1362 3.63793"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="1.90553 -0.0300206"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-0.0150958 -3.02455"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-8.74371 -0.244457"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="0.378619 -0.74983"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="438.681" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="438.681486"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="168" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="595.337 272.26 0"/>
          <Point WireName="2:I2_f2" Position="479.527 261.771 0"/>
          <Point WireName="3:J2_j2" Position="274.878 248.479 0"/>
          <Point WireName="4:E3_e3" Position="590.304 339.097 0"/>
          <Point WireName="5:F3_j3" Position="349.467 325.987 0"/>
          <Point WireName="6:K3_k3" Position="210.69 313.68 0"/>
          <Point WireName="7:E4_e4" Position="587.527 405.629 0"/>
          <Point WireName="8:J4_f4" Position="443.643 399.388 0"/>
          <Point WireName="9:K4_k4" Position="205.474 381.437 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="479.527 261.771 0 1" PositionInProbeFrame="31.2595 9.71245 0.85099 1"/>
          <MiddleWire PositionInImageFrame="349.467 325.987 0 1" PositionInProbeFrame="35.4493 20.1162 0.731901 1"/>
          <MiddleWire PositionInImageFrame="443.643 399.388 0 1" PositionInProbeFrame="41.1192 12.9048 1.73468 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.52927"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.95374"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.41629"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="1.92813 1.92792"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-5.63054 -1.15751"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="0.464684 -0.0377758"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="0.747205 -0.305633"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="15.3601 4.05309"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.92769 0.455311"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="1.82208 -2.84506"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-6.99447 0.150669"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="2.56337 -0.859172"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="438.759" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="438.759371"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="169" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="595.486 272.77 0"/>
          <Point WireName="2:I2_f2" Position="478.644 262.07 0"/>
          <Point WireName="3:J2_j2" Position="275.552 249.53 0"/>
          <Point WireName="4:E3_e3" Position="591.104 339.347 0"/>
          <Point WireName="5:F3_j3" Position="350.469 326.644 0"/>
          <Point WireName="6:K3_k3" Position="211.006 314.312 0"/>
          <Point WireName="7:E4_e4" Position="588.123 405.817 0"/>
          <Point WireName="8:J4_f4" Position="441.838 399.852 0"/>
          <Point WireName="9:K4_k4" Position="205.644 381.567 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="478.644 262.07 0 1" PositionInProbeFrame="31.2943 9.6865 0.877924 1"/>
          <MiddleWire PositionInImageFrame="350.469 326.644 0 1" PositionInProbeFrame="35.4839 19.9357 0.582114 1"/>
          <MiddleWire PositionInImageFrame="441.838 399.852 0 1" PositionInProbeFrame="41.1536 12.9655 1.82793 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.54792"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.77415"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.50553"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="0.448666 1.90068"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-6.9969 -1.29325"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-0.49947 0.547855"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-0.0622814 -0.609564"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="13.0982 4.10224"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="2.62385 0.621417"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="0.82881 -3.22604"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-8.77639 0.187141"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="1.13379 -1.21094"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="438.838" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="438.838486"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="170" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="595.278 273.557 0"/>
          <Point WireName="2:I2_f2" Position="477.934 262.655 0"/>
          <Point WireName="3:J2_j2" Position="275.275 250.944 0"/>
          <Point WireName="4:E3_e3" Position="591.173 340.143 0"/>
          <Point WireName="5:F3_j3" Position="350.574 327.181 0"/>
          <Point WireName="6:K3_k3" Position="210.858 315.763 0"/>
          <Point WireName="7:E4_e4" Position="588.063 406.377 0"/>
          <Point WireName="8:J4_f4" Position="440.545 400.317 0"/>
          <Point WireName="9:K4_k4" Position="205.211 381.894 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="477.934 262.655 0 1" PositionInProbeFrame="31.2892 9.81065 0.797435 1"/>
          <MiddleWire PositionInImageFrame="350.574 327.181 0 1" PositionInProbeFrame="35.48 20.0002 0.409257 1"/>
          <MiddleWire PositionInImageFrame="440.545 400.317 0 1" PositionInProbeFrame="41.1506 13.1395 1.79224 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.47478"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.61684"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.48881"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="1.40396 2.66716"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-5.7259 -0.687083"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="0.385294 1.89844"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.16909 0.147683"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="13.158 4.48352"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.63529 1.98102"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="1.93031 -2.72311"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-7.72687 0.658272"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="1.85833 -0.992465"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="438.917" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="438.916757"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="171" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="595.53 274.988 0"/>
          <Point WireName="2:I2_f2" Position="477.092 264.23 0"/>
          <Point WireName="3:J2_j2" Position="275.29 251.995 0"/>
          <Point WireName="4:E3_e3" Position="591.893 341.675 0"/>
          <Point WireName="5:F3_j3" Position="351.494 327.663 0"/>
          <Point WireName="6:K3_k3" Position="210.499 316.356 0"/>
          <Point WireName="7:E4_e4" Position="588.354 407.928 0"/>
          <Point WireName="8:J4_f4" Position="439.429 401.274 0"/>
          <Point WireName="9:K4_k4" Position="204.541 384.117 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="477.092 264.23 0 1" PositionInProbeFrame="31.4012 9.89519 0.862221 1"/>
          <MiddleWire PositionInImageFrame="351.494 327.663 0 1" PositionInProbeFrame="35.6026 19.9337 0.409363 1"/>
          <MiddleWire PositionInImageFrame="439.429 401.274 0 1" PositionInProbeFrame="41.2616 13.2259 1.80956 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.53339"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.59824"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.50641"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="1.62693 2.56849"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-5.90773 -0.619057"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="0.370637 1.35005"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.85343 0.136289"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="13.0252 3.29628"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.23975 0.946631"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="2.17788 -2.73002"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-7.89244 0.0938483"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="1.14505 -0.412631"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="438.995" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="438.994971"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="172" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="595.37 275.279 0"/>
          <Point WireName="2:I2_f2" Position="474.897 265.756 0"/>
          <Point WireName="3:J2_j2" Position="274.897 253.211 0"/>
          <Point WireName="4:E3_e3" Position="592.392 342.513 0"/>
          <Point WireName="5:F3_j3" Position="355.921 328.952 0"/>
          <Point WireName="6:K3_k3" Position="210.434 318.106 0"/>
          <Point WireName="7:E4_e4" Position="588.882 408.424 0"/>
          <Point WireName="8:J4_f4" Position="437.615 402.138 0"/>
          <Point WireName="9:K4_k4" Position="204.808 386.202 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="474.897 265.756 0 1" PositionInProbeFrame="31.4186 10.0537 1.09791 1"/>
          <MiddleWire PositionInImageFrame="355.921 328.952 0 1" PositionInProbeFrame="35.6782 19.646 0.959977 1"/>
          <MiddleWire PositionInImageFrame="437.615 402.138 0 1" PositionInProbeFrame="41.2748 13.4132 1.99806 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.76506"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.09824"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.70691"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="1.30837 2.68115"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-7.61401 0.780672"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-0.188336 2.41017"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="2.2082 0.784806"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="16.3334 4.34735"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="3.02161 2.53371"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="2.57508 -2.4353"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-8.91037 0.830798"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="1.27287 1.49968"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="439.073" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="439.072557"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="173" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="595.531 275.995 0"/>
          <Point WireName="2:I2_f2" Position="473.842 266.214 0"/>
          <Point WireName="3:J2_j2" Position="274.751 253.611 0"/>
          <Point WireName="4:E3_e3" Position="592.808 343.852 0"/>
          <Point WireName="5:F3_j3" Position="357.625 330.008 0"/>
          <Point WireName="6:K3_k3" Position="210.363 318.478 0"/>
          <Point WireName="7:E4_e4" Position="589.63 409.35 0"/>
          <Point WireName="8:J4_f4" Position="435.975 402.362 0"/>
          <Point WireName="9:K4_k4" Position="204.54 386.551 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="473.842 266.214 0 1" PositionInProbeFrame="31.4393 10.0987 1.05583 1"/>
          <MiddleWire PositionInImageFrame="357.625 330.008 0 1" PositionInProbeFrame="35.7224 19.4808 0.937846 1"/>
          <MiddleWire PositionInImageFrame="435.975 402.362 0 1" PositionInProbeFrame="41.2975 13.5331 2.01147 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.72322"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.0476"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.73061"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="0.952177 3.06867"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-7.90479 0.951941"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-0.856185 2.35009"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="2.10268 1.77492"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="15.5972 4.82186"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="2.42393 2.39992"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="2.79805 -1.87793"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-9.25082 0.752996"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="0.473524 1.32199"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="439.151" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="439.150743"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="174" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="594.7 276.251 0"/>
          <Point WireName="2:I2_f2" Position="472.703 266.432 0"/>
          <Point WireName="3:J2_j2" Position="274.971 254.46 0"/>
          <Point WireName="4:E3_e3" Position="593.088 344.367 0"/>
          <Point WireName="5:F3_j3" Position="359.526 331.479 0"/>
          <Point WireName="6:K3_k3" Position="210.403 319.927 0"/>
          <Point WireName="7:E4_e4" Position="589.431 409.446 0"/>
          <Point WireName="8:J4_f4" Position="433.964 402.606 0"/>
          <Point WireName="9:K4_k4" Position="205.142 387.515 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="472.703 266.432 0 1" PositionInProbeFrame="31.4572 10.1068 0.940237 1"/>
          <MiddleWire PositionInImageFrame="359.526 331.479 0 1" PositionInProbeFrame="35.7682 19.3068 0.951258 1"/>
          <MiddleWire PositionInImageFrame="433.964 402.606 0 1" PositionInProbeFrame="41.3202 13.6686 2.05125 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.60806"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="2.03118"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.78121"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-0.376858 2.98034"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-8.26993 0.878346"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-1.138 2.7614"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.88328 1.92817"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="15.1332 5.73277"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="1.96063 3.37521"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="2.09923 -2.16049"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-9.96989 0.697908"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="0.572249 1.79594"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="439.23" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="439.229514"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="175" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="594.444 276.883 0"/>
          <Point WireName="2:I2_f2" Position="471.192 266.697 0"/>
          <Point WireName="3:J2_j2" Position="274.536 254.904 0"/>
          <Point WireName="4:E3_e3" Position="592.98 344.915 0"/>
          <Point WireName="5:F3_j3" Position="359.813 332.458 0"/>
          <Point WireName="6:K3_k3" Position="210.609 319.98 0"/>
          <Point WireName="7:E4_e4" Position="588.478 409.504 0"/>
          <Point WireName="8:J4_f4" Position="432.472 402.824 0"/>
          <Point WireName="9:K4_k4" Position="205.207 388.018 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="471.192 266.697 0 1" PositionInProbeFrame="31.4634 10.2498 1.00258 1"/>
          <MiddleWire PositionInImageFrame="359.813 332.458 0 1" PositionInProbeFrame="35.7724 19.3132 0.793414 1"/>
          <MiddleWire PositionInImageFrame="432.472 402.824 0 1" PositionInProbeFrame="41.3238 13.7799 1.99478 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.68298"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.87946"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.73551"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-0.134178 3.53805"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-8.45815 1.09736"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-1.0787 3.05366"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="2.27812 2.38099"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="14.6462 6.47072"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="2.6636 3.23951"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="1.65289 -2.21876"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-9.7353 0.846766"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="1.13792 2.08761"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="439.307" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="439.307457"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="176" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="594.591 276.953 0"/>
          <Point WireName="2:I2_f2" Position="470.18 266.627 0"/>
          <Point WireName="3:J2_j2" Position="274.097 254.996 0"/>
          <Point WireName="4:E3_e3" Position="592.802 344.885 0"/>
          <Point WireName="5:F3_j3" Position="360.446 333.052 0"/>
          <Point WireName="6:K3_k3" Position="210.254 319.606 0"/>
          <Point WireName="7:E4_e4" Position="587.988 409.68 0"/>
          <Point WireName="8:J4_f4" Position="430.948 402.875 0"/>
          <Point WireName="9:K4_k4" Position="204.951 388.144 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="470.18 266.627 0 1" PositionInProbeFrame="31.4906 10.2373 1.00039 1"/>
          <MiddleWire PositionInImageFrame="360.446 333.052 0 1" PositionInProbeFrame="35.8138 19.1456 0.738155 1"/>
          <MiddleWire PositionInImageFrame="430.948 402.875 0 1" PositionInProbeFrame="41.3521 13.7768 1.94926 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.68493"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.79485"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.68722"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-1.12604 3.27369"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-9.64798 0.6994"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-2.65759 2.65153"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="0.953585 1.98866"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="12.6501 6.47991"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="1.16083 2.31116"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="0.00824224 -2.43364"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-10.9823 0.530682"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-0.273635 1.63217"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="439.385" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="439.385143"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="177" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="594.488 277.09 0"/>
          <Point WireName="2:I2_f2" Position="469.232 265.985 0"/>
          <Point WireName="3:J2_j2" Position="273.528 254.808 0"/>
          <Point WireName="4:E3_e3" Position="592.803 344.549 0"/>
          <Point WireName="5:F3_j3" Position="361.728 332.618 0"/>
          <Point WireName="6:K3_k3" Position="208.908 319.104 0"/>
          <Point WireName="7:E4_e4" Position="587.524 409.501 0"/>
          <Point WireName="8:J4_f4" Position="428.704 401.937 0"/>
          <Point WireName="9:K4_k4" Position="203.943 387.398 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="469.232 265.985 0 1" PositionInProbeFrame="31.6528 10.3625 0.792452 1"/>
          <MiddleWire PositionInImageFrame="361.728 332.618 0 1" PositionInProbeFrame="36.0133 19.0694 0.695659 1"/>
          <MiddleWire PositionInImageFrame="428.704 401.937 0 1" PositionInProbeFrame="41.5206 13.9744 1.79701 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.51362"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.72698"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.58976"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-0.162673 1.02597"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-7.79342 -2.29304"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-2.15937 -0.141102"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="2.01153 -0.772327"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="12.3919 3.28187"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="0.872416 -0.878036"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="0.59144 -5.07661"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-9.65007 -2.80433"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-0.233499 -1.84073"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="439.465" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="439.464743"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="178" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="593.611 278.023 0"/>
          <Point WireName="2:I2_f2" Position="468.511 267.306 0"/>
          <Point WireName="3:J2_j2" Position="274.233 256.185 0"/>
          <Point WireName="4:E3_e3" Position="592.175 345.766 0"/>
          <Point WireName="5:F3_j3" Position="362.833 333.739 0"/>
          <Point WireName="6:K3_k3" Position="209.443 319.678 0"/>
          <Point WireName="7:E4_e4" Position="587.031 410.456 0"/>
          <Point WireName="8:J4_f4" Position="426.572 402.986 0"/>
          <Point WireName="9:K4_k4" Position="203.711 387.849 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="468.511 267.306 0 1" PositionInProbeFrame="31.7371 10.3357 0.533986 1"/>
          <MiddleWire PositionInImageFrame="362.833 333.739 0 1" PositionInProbeFrame="36.1156 18.9336 0.498725 1"/>
          <MiddleWire PositionInImageFrame="426.572 402.986 0 1" PositionInProbeFrame="41.6126 14.0662 1.68027 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.24703"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.50358"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.47991"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-1.50245 0.569599"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-7.2399 -2.27719"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-1.92006 -0.238858"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="0.92617 -0.972219"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="10.523 2.75429"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="0.94735 -1.82442"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-0.352549 -5.5675"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-9.7635 -3.07801"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-0.919093 -2.93866"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="439.543" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="439.542700"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="179" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="591.788 278.991 0"/>
          <Point WireName="2:I2_f2" Position="466.883 268.231 0"/>
          <Point WireName="3:J2_j2" Position="273.729 257.492 0"/>
          <Point WireName="4:E3_e3" Position="592.116 346.426 0"/>
          <Point WireName="5:F3_j3" Position="362.772 334.659 0"/>
          <Point WireName="6:K3_k3" Position="209.496 320.485 0"/>
          <Point WireName="7:E4_e4" Position="586.403 411.16 0"/>
          <Point WireName="8:J4_f4" Position="424.204 403.812 0"/>
          <Point WireName="9:K4_k4" Position="203.23 388.532 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="466.883 268.231 0 1" PositionInProbeFrame="31.7355 10.4164 0.35296 1"/>
          <MiddleWire PositionInImageFrame="362.772 334.659 0 1" PositionInProbeFrame="36.1141 18.9817 0.225224 1"/>
          <MiddleWire PositionInImageFrame="424.204 403.812 0 1" PositionInProbeFrame="41.621 14.28 1.67515 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.0628"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.23824"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.48155"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-2.38893 1.40586"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-6.77429 -1.45595"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-1.48322 0.809818"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="1.79129 -0.470472"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="9.7179 3.31134"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="1.92978 -1.32853"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-0.0682814 -5.04748"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-9.5467 -2.38833"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-0.483443 -2.59329"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="439.621" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="439.621400"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="180" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="591.325 279.878 0"/>
          <Point WireName="2:I2_f2" Position="465.135 269.432 0"/>
          <Point WireName="3:J2_j2" Position="273.018 259.061 0"/>
          <Point WireName="4:E3_e3" Position="591.887 347.104 0"/>
          <Point WireName="5:F3_j3" Position="361.476 335.659 0"/>
          <Point WireName="6:K3_k3" Position="208.572 322.072 0"/>
          <Point WireName="7:E4_e4" Position="585.846 412.125 0"/>
          <Point WireName="8:J4_f4" Position="422.186 404.805 0"/>
          <Point WireName="9:K4_k4" Position="202.558 389.832 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="465.135 269.432 0 1" PositionInProbeFrame="31.7666 10.4268 0.395265 1"/>
          <MiddleWire PositionInImageFrame="361.476 335.659 0 1" PositionInProbeFrame="36.1267 18.9094 -0.0885487 1"/>
          <MiddleWire PositionInImageFrame="422.186 404.805 0 1" PositionInProbeFrame="41.6526 14.3016 1.67623 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.112"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="0.912814"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.47828"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-3.9812 1.91724"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-8.66579 -0.633668"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-3.31628 1.82653"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="0.41286 -0.189491"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="5.85396 3.69101"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-0.136103 -0.350218"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-1.79642 -4.50084"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-11.3205 -1.80495"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-2.31823 -1.92264"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="439.699" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="439.698843"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="181" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="589.934 280.956 0"/>
          <Point WireName="2:I2_f2" Position="462.042 271.468 0"/>
          <Point WireName="3:J2_j2" Position="272.107 260.191 0"/>
          <Point WireName="4:E3_e3" Position="590.325 347.857 0"/>
          <Point WireName="5:F3_j3" Position="364.553 337.296 0"/>
          <Point WireName="6:K3_k3" Position="207.787 323.649 0"/>
          <Point WireName="7:E4_e4" Position="584.948 413.679 0"/>
          <Point WireName="8:J4_f4" Position="417.775 406.547 0"/>
          <Point WireName="9:K4_k4" Position="201.681 390.623 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="462.042 271.468 0 1" PositionInProbeFrame="31.7909 10.5452 0.717629 1"/>
          <MiddleWire PositionInImageFrame="364.553 337.296 0 1" PositionInProbeFrame="36.2128 18.5934 0.546925 1"/>
          <MiddleWire PositionInImageFrame="417.775 406.547 0 1" PositionInProbeFrame="41.6811 14.5669 2.13614 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.45333"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.49988"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.95117"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.17646 2.91586"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-12.3442 1.31204"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-5.03094 2.81022"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-1.95743 0.4689"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="7.7556 5.15975"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-1.72758 1.05178"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-3.50555 -3.05729"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-16.17 -0.182282"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-4.00497 -1.32298"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="439.777" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="439.776843"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="182" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="589.536 281.365 0"/>
          <Point WireName="2:I2_f2" Position="458.931 273.062 0"/>
          <Point WireName="3:J2_j2" Position="271.138 261.639 0"/>
          <Point WireName="4:E3_e3" Position="589.388 348.991 0"/>
          <Point WireName="5:F3_j3" Position="367.177 339.349 0"/>
          <Point WireName="6:K3_k3" Position="206.231 325.672 0"/>
          <Point WireName="7:E4_e4" Position="584.819 414.488 0"/>
          <Point WireName="8:J4_f4" Position="414.959 407.623 0"/>
          <Point WireName="9:K4_k4" Position="199.989 392.601 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="458.931 273.062 0 1" PositionInProbeFrame="31.6987 10.7892 0.835247 1"/>
          <MiddleWire PositionInImageFrame="367.177 339.349 0 1" PositionInProbeFrame="36.1733 18.3558 0.81192 1"/>
          <MiddleWire PositionInImageFrame="414.959 407.623 0 1" PositionInProbeFrame="41.5801 14.7538 2.05079 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.5953"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.75473"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.87995"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-6.06991 4.60317"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-13.2856 4.24501"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-5.49138 5.4169"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-2.39692 2.8601"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="8.53464 8.22982"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-2.78199 4.18756"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-3.14471 -1.01275"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-16.1678 2.22105"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-5.20247 1.74738"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="439.856" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="439.856071"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="183" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="588.547 283.305 0"/>
          <Point WireName="2:I2_f2" Position="456.453 273.921 0"/>
          <Point WireName="3:J2_j2" Position="270.382 262.627 0"/>
          <Point WireName="4:E3_e3" Position="588.225 351.001 0"/>
          <Point WireName="5:F3_j3" Position="367.862 340.329 0"/>
          <Point WireName="6:K3_k3" Position="204.409 327.267 0"/>
          <Point WireName="7:E4_e4" Position="583.402 416.107 0"/>
          <Point WireName="8:J4_f4" Position="411.678 408.497 0"/>
          <Point WireName="9:K4_k4" Position="198.668 393.573 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="456.453 273.921 0 1" PositionInProbeFrame="31.7147 10.92 0.977032 1"/>
          <MiddleWire PositionInImageFrame="367.862 340.329 0 1" PositionInProbeFrame="36.2166 18.1893 0.968331 1"/>
          <MiddleWire PositionInImageFrame="411.678 408.497 0 1" PositionInProbeFrame="41.5941 14.9002 2.12634 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.7642"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.90424"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.98705"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-7.2831 6.42761"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-15.1064 5.00802"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-6.47079 6.19379"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-3.7774 4.72912"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="7.66591 8.91359"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-4.8206 5.52683"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-4.77285 0.440056"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-18.3432 2.96656"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-6.73407 2.43793"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="439.934" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="439.933657"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="184" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="587.576 284.405 0"/>
          <Point WireName="2:I2_f2" Position="453.727 274.77 0"/>
          <Point WireName="3:J2_j2" Position="269.347 263.768 0"/>
          <Point WireName="4:E3_e3" Position="586.928 352.314 0"/>
          <Point WireName="5:F3_j3" Position="367.699 340.954 0"/>
          <Point WireName="6:K3_k3" Position="201.86 328.472 0"/>
          <Point WireName="7:E4_e4" Position="581.536 417.478 0"/>
          <Point WireName="8:J4_f4" Position="408.791 409.206 0"/>
          <Point WireName="9:K4_k4" Position="197.531 394.562 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="453.727 274.77 0 1" PositionInProbeFrame="31.8511 11.0786 1.0242 1"/>
          <MiddleWire PositionInImageFrame="367.699 340.954 0 1" PositionInProbeFrame="36.3714 18.0613 0.941593 1"/>
          <MiddleWire PositionInImageFrame="408.791 409.206 0 1" PositionInProbeFrame="41.7237 15.0101 2.00089 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.82751"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.86849"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.8956"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-8.14949 5.63662"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-16.217 4.02233"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-7.39991 5.33983"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-4.95678 4.1228"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="5.40988 7.40298"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-7.24977 4.68895"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-6.50767 -0.135523"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-18.9198 1.81566"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-7.73804 1.35616"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="440.011" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="440.011029"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="185" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="586.615 285.019 0"/>
          <Point WireName="2:I2_f2" Position="452.504 275.06 0"/>
          <Point WireName="3:J2_j2" Position="269.254 264.496 0"/>
          <Point WireName="4:E3_e3" Position="585.802 352.889 0"/>
          <Point WireName="5:F3_j3" Position="367.91 341.518 0"/>
          <Point WireName="6:K3_k3" Position="200.879 329.252 0"/>
          <Point WireName="7:E4_e4" Position="580.352 417.734 0"/>
          <Point WireName="8:J4_f4" Position="407.628 409.457 0"/>
          <Point WireName="9:K4_k4" Position="196.526 395.592 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="452.504 275.06 0 1" PositionInProbeFrame="31.9494 11.2374 1.05256 1"/>
          <MiddleWire PositionInImageFrame="367.91 341.518 0 1" PositionInProbeFrame="36.4878 18.0795 1.02832 1"/>
          <MiddleWire PositionInImageFrame="407.628 409.457 0 1" PositionInProbeFrame="41.8172 15.1086 1.89502 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.84453"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.93023"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.79852"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-7.85621 4.89915"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-15.694 2.97082"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-6.23692 4.66186"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-4.81858 3.32883"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="6.11542 6.5103"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-6.96543 4.03461"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-6.41731 -1.26759"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-18.048 0.701262"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-7.4674 0.934594"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="440.09" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="440.090029"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="186" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="585.344 286.068 0"/>
          <Point WireName="2:I2_f2" Position="449.59 275.947 0"/>
          <Point WireName="3:J2_j2" Position="269.167 264.221 0"/>
          <Point WireName="4:E3_e3" Position="584.8 353.642 0"/>
          <Point WireName="5:F3_j3" Position="368.917 341.567 0"/>
          <Point WireName="6:K3_k3" Position="200.783 329.216 0"/>
          <Point WireName="7:E4_e4" Position="579.603 418.501 0"/>
          <Point WireName="8:J4_f4" Position="405.551 409.681 0"/>
          <Point WireName="9:K4_k4" Position="195.648 395.922 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="449.59 275.947 0 1" PositionInProbeFrame="31.974 11.4234 1.21868 1"/>
          <MiddleWire PositionInImageFrame="368.917 341.567 0 1" PositionInProbeFrame="36.5175 17.9597 1.00571 1"/>
          <MiddleWire PositionInImageFrame="405.551 409.681 0 1" PositionInProbeFrame="41.8275 15.1996 1.8131 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="2.0343"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.90195"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.74889"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-9.18163 5.6513"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-17.4263 3.65261"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-6.38181 4.12383"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-5.85623 3.76763"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="5.34991 6.15844"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-7.10061 3.72516"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-7.18361 -0.831285"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-18.402 0.720981"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-8.36585 0.972746"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="440.168" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="440.167886"/>
        </TrackedFrame>
      </Frame>
      <Frame Index="187" SegmentationStatus="OK">
        <SegmentedPoints>
          <Point WireName="1:E2_e2" Position="584.589 286.405 0"/>
          <Point WireName="2:I2_f2" Position="448.008 276.599 0"/>
          <Point WireName="3:J2_j2" Position="268.478 264.395 0"/>
          <Point WireName="4:E3_e3" Position="584.223 353.594 0"/>
          <Point WireName="5:F3_j3" Position="368.988 342.02 0"/>
          <Point WireName="6:K3_k3" Position="200.642 329.457 0"/>
          <Point WireName="7:E4_e4" Position="580.46 418.592 0"/>
          <Point WireName="8:J4_f4" Position="403.864 410.014 0"/>
          <Point WireName="9:K4_k4" Position="194.82 396.432 0"/>
        </SegmentedPoints>
        <MiddleWires>
          <MiddleWire PositionInImageFrame="448.008 276.599 0 1" PositionInProbeFrame="32.0802 11.5613 1.10088 1"/>
          <MiddleWire PositionInImageFrame="368.988 342.02 0 1" PositionInProbeFrame="36.6228 17.9865 0.777863 1"/>
          <MiddleWire PositionInImageFrame="403.864 410.014 0 1" PositionInProbeFrame="41.9379 15.422 1.76698 1"/>
        </MiddleWires>
        <ReprojectionError3DList>
          <ReprojectionError3D WireName="2:I2_f2" ErrorMm="1.9208"/>
          <ReprojectionError3D WireName="5:F3_j3" ErrorMm="1.66094"/>
          <ReprojectionError3D WireName="8:J4_f4" ErrorMm="1.70149"/>
        </ReprojectionError3DList>
        <ReprojectionError2DList>
          <ReprojectionError2D WireName="1:E2_e2" ErrorPx="-8.88807 4.33837"/>
          <ReprojectionError2D WireName="2:I2_f2" ErrorPx="-16.5717 2.74605"/>
          <ReprojectionError2D WireName="3:J2_j2" ErrorPx="-6.02259 2.65344"/>
          <ReprojectionError2D WireName="4:E3_e3" ErrorPx="-5.3694 2.04278"/>
          <ReprojectionError2D WireName="5:F3_j3" ErrorPx="4.52426 4.81367"/>
          <ReprojectionError2D WireName="6:K3_k3" ErrorPx="-6.17861 2.29628"/>
          <ReprojectionError2D WireName="7:E4_e4" ErrorPx="-5.2469 -2.44431"/>
          <ReprojectionError2D WireName="8:J4_f4" ErrorPx="-17.0221 -0.519121"/>
          <ReprojectionError2D WireName="9:K4_k4" ErrorPx="-8.11526 -0.213426"/>
        </ReprojectionError2DList>
        <TrackedFrame Timestamp="440.246" ImageDataValid="true" NumberOfBits="8" FrameSize="820 616">
          <CustomFrameField Name="Timestamp" Value="440.246214"/>
        </TrackedFrame>
      </Frame>
    </CalibrationData>
  </ErrorReport>
  <CalibrationFile Timestamp="110713_202547" FileName="110713_202547.Calibration.results.xml"/>
</ProbeCalibrationResult>
