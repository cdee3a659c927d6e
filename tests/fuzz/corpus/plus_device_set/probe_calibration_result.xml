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
    </ErrorReport>
</ProbeCalibrationResult>
