# Included by ctest after each test folder's discovered tests (bifurc_test_executable): the
# slowest tests get a COST, so that a parallel ctest starts them first. ctest orders by the
# times it recorded in a previous run (build*/Testing/Temporary/CTestCostData.txt); a fresh
# clone, as in CI, has none and would run the tests in declaration order, which puts the
# slowest (tools_tests) last and leaves one core idle while they finish. The costs are seconds
# measured under the sanitizers (tools/test.sh --asan, 2026-12-21); for tests the sanitizer
# build skips (the full regression suite, the browser pages, Slurm) about twice their plain
# seconds. Only their order matters.
foreach(pair
    "RegressionSuite.PassesAgainstItsBaseline;40"
    "ReportPages.run;40"
    "BadInputs.EveryRowFailsWithItsOneLineExitTwoAndNoResult;34"
    "ReportPages.suite;32"
    "RegressionSuite.ALargeDeltaSFailsTheRegressionSuite;30"
    "CliCalibrate.SimulatesSolvesRecalibratesAndScansWithTheEstimate;28"
    "CliCalibrate.PlusRecordingsCalibrateWithoutAPriorAsPlusDoes;35"
    "CliCalibrate.FreehandPlusRecordingRecoversSpacingSkewPoseAndDelay;10"
    "ReportPages.sweep;28"
    "SlurmShardedSweep;26"
    "SweepCli.ADiskCacheHitGivesTheRowsOfAColdRun;16"
    "SimulateWireCalibration.RecoversFiveMillimetresFiveDegreesFiftyMilliseconds;16"
    "Runner.DegradedReachesItsTargetIouOnThreeAnatomies;15"
    "RegressionSuite.ARunThatRegressesFailsItWhileTheAggregateImproves;14"
    "RegressionSuite.AWrongThresholdFailsIt;14"
    "CliFormats.ExportedFilesReadIndependentlyAndDetectAsTheFolder;13"
    "AnatomyCache.TwoProcessesFillingItAtOnceAgreeWithARunWithoutIt;13"
    "PhantomDeterminism.SameMeshBytesInOneProcessAndAcrossProcesses;12"
    "Segmentation.PaperProfilesEventRatesOnTheMasksAreTheirConfiguredRates;7"
    "LearnedBackend.ShippedModelReachesIou08OnUnseenScansOfEveryPreset;12"
    "Dataset.SplitsByAnatomyReproduciblyWithTheDocumentedCounts;9"
    "ErosionTree.EqualsFastErosionForEveryDeltaS;9"
    "CliCalibrate.EstimatedWithoutAFileCalibratesInline;9"
    "Runner.PigInsertionRangeRunsAlongTheScannedParentAndCanBeEmpty;9"
    "LearnedBackend.OneEpochOnATinyDataSetExportsAModelTheBackendLoads;9"
    "Runner.HumanInsertionRangeEndsAtTheInguinalLigament;9"
    "Runner.DownstreamKeysReuseUpstreamStages;9")
  list(GET pair 0 name)
  list(GET pair 1 cost)
  # A name of another folder is ignored (this file runs once per folder; `if(TEST)` does not
  # see tests in ctest's scripts).
  set_tests_properties("${name}" PROPERTIES COST ${cost})
endforeach()
