# The bad-input catalogue. docs/bad-inputs.md is generated from this file
# (tools/scripts/update-docs.sh); tests/tools/cli/bad_inputs_test.cc runs every case.
#
# Each case: id, area (what reads the input), case (the bad input in words), sweep (start from a
# valid 6-frame recorded sweep in {dir}/sweep), edit (changes to files: write, append, replace
# [regex, text] optionally on one line, copy (from a file), remove, mkdir, fifo, image {width, height, type}), run (the
# bifurc command line), out (the --out folder, default {dir}/out; a stale result.json is put
# there first unless stale: false), names (what the line must name: file, key, value) and
# expect (the exact line on stderr). {dir}: the case's folder; {src}: the source tree; {long}: a
# name of 300 characters (longer than a file name may be).
cases:
  # --- recorded sweep: the folder and sweep.yaml (bifurc detect) ---
  - id: sweep-folder-missing
    area: recorded sweep
    case: the sweep folder does not exist
    run: detect {dir}/nothing --out {dir}/out
    names: ["{dir}/nothing"]
    expect: "bifurc: {dir}/nothing: not a directory (expected a recorded sweep)"
  - id: sweep-yaml-missing
    area: sweep.yaml
    case: sweep.yaml missing
    sweep: true
    edit: [{file: "{dir}/sweep/sweep.yaml", remove: true}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/sweep.yaml"]
    expect: "bifurc: {dir}/sweep/sweep.yaml: missing (a recorded sweep needs sweep.yaml)"
  - id: sweep-yaml-empty
    area: sweep.yaml
    case: sweep.yaml empty (0 bytes)
    sweep: true
    edit: [{file: "{dir}/sweep/sweep.yaml", write: ""}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/sweep.yaml", empty]
    expect: "bifurc: {dir}/sweep/sweep.yaml: empty file (expected the sweep header: image_width_px, image_height_px, pixel_spacing_mm, X_PI, frames)"
  - id: sweep-yaml-comments-only
    area: sweep.yaml
    case: sweep.yaml holds only a comment
    sweep: true
    edit: [{file: "{dir}/sweep/sweep.yaml", write: "# recorded by robot 3\n"}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/sweep.yaml", empty]
    expect: "bifurc: {dir}/sweep/sweep.yaml: empty file (expected the sweep header: image_width_px, image_height_px, pixel_spacing_mm, X_PI, frames)"
  - id: sweep-yaml-unreadable
    area: sweep.yaml
    case: sweep.yaml is a folder (cannot be read as a file)
    sweep: true
    edit: [{file: "{dir}/sweep/sweep.yaml", mkdir: true}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/sweep.yaml"]
    expect: "bifurc: {dir}/sweep/sweep.yaml: is a directory, not a file"
  - id: sweep-yaml-syntax
    area: sweep.yaml
    case: a YAML syntax error (unclosed list)
    sweep: true
    edit: [{file: "{dir}/sweep/sweep.yaml", replace: ["\\[0.1484375, 0.1953125\\]", "[0.1484375, 0.1953125"]}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/sweep.yaml:"]
    expect: "bifurc: {dir}/sweep/sweep.yaml:5:5: invalid YAML: end of sequence flow not found"
  - id: sweep-yaml-unknown-key
    area: sweep.yaml
    case: an unknown key
    sweep: true
    edit: [{file: "{dir}/sweep/sweep.yaml", append: "image_depth_px: 3\n"}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/sweep.yaml:10:1", image_depth_px]
    expect: "bifurc: {dir}/sweep/sweep.yaml:10:1: image_depth_px: unknown key (known keys here: image_width_px, image_height_px, pixel_spacing_mm, X_PI, pose_time_offset_s, frames)"
  - id: sweep-yaml-duplicate-key
    area: sweep.yaml
    case: a key twice (yaml-cpp would keep one silently)
    sweep: true
    edit: [{file: "{dir}/sweep/sweep.yaml", append: "image_width_px: 128\n"}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/sweep.yaml:10:1", image_width_px, duplicate]
    expect: "bifurc: {dir}/sweep/sweep.yaml:10:1: image_width_px: duplicate key (first at line 2)"
  - id: sweep-yaml-second-document
    area: sweep.yaml
    case: a second YAML document after `---`
    sweep: true
    edit: [{file: "{dir}/sweep/sweep.yaml", append: "---\nimage_width_px: 128\n"}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/sweep.yaml:10:1", "---"]
    expect: "bifurc: {dir}/sweep/sweep.yaml:10:1: a second YAML document (---): a file holds exactly one"
  - id: sweep-yaml-wrong-type
    area: sweep.yaml
    case: a word where a number belongs
    sweep: true
    edit: [{file: "{dir}/sweep/sweep.yaml", replace: ["image_width_px: 256", "image_width_px: wide"]}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/sweep.yaml:2:17", image_width_px, wide]
    expect: "bifurc: {dir}/sweep/sweep.yaml:2:17: image_width_px: must be an integer (got 'wide')"
  - id: sweep-yaml-nan
    area: sweep.yaml
    case: a NaN pixel spacing
    sweep: true
    edit: [{file: "{dir}/sweep/sweep.yaml", replace: ["\\[0.1484375,", "[.nan,"]}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/sweep.yaml:4:20", pixel_spacing_mm, ".nan"]
    expect: "bifurc: {dir}/sweep/sweep.yaml:4:20: pixel_spacing_mm: must be finite (got '.nan')"
  - id: sweep-yaml-inf
    area: sweep.yaml
    case: an infinite clock offset
    sweep: true
    edit: [{file: "{dir}/sweep/sweep.yaml", replace: ["pose_time_offset_s: 0", "pose_time_offset_s: -.inf"]}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/sweep.yaml:8:21", pose_time_offset_s, "-.inf"]
    expect: "bifurc: {dir}/sweep/sweep.yaml:8:21: pose_time_offset_s: must be finite (got '-.inf')"
  - id: sweep-yaml-out-of-range
    area: sweep.yaml
    case: an image width of 0
    sweep: true
    edit: [{file: "{dir}/sweep/sweep.yaml", replace: ["image_width_px: 256", "image_width_px: 0"]}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/sweep.yaml:2:17", image_width_px, "got 0"]
    expect: "bifurc: {dir}/sweep/sweep.yaml:2:17: image_width_px: must be in [1, 16384] (got 0)"
  - id: sweep-yaml-integer-overflow
    area: sweep.yaml
    case: an image width beyond a 32-bit integer
    sweep: true
    edit: [{file: "{dir}/sweep/sweep.yaml", replace: ["image_width_px: 256", "image_width_px: 99999999999"]}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/sweep.yaml:2:17", image_width_px, "99999999999"]
    expect: "bifurc: {dir}/sweep/sweep.yaml:2:17: image_width_px: must be an integer in [-2147483648, 2147483647] (got '99999999999')"
  - id: sweep-yaml-non-unit-quaternion
    area: sweep.yaml
    case: a calibration rotation that is not a unit quaternion
    sweep: true
    edit: [{file: "{dir}/sweep/sweep.yaml", replace: ["rotation_wxyz: \\[1, 0, 0, 0\\]", "rotation_wxyz: [1, 1, 0, 0]"]}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/sweep.yaml:7:18", X_PI.rotation_wxyz, "1.41421"]
    expect: "bifurc: {dir}/sweep/sweep.yaml:7:18: X_PI.rotation_wxyz: must be a unit quaternion (norm within 1e-3 of 1) (got 1.41421 = norm)"
  - id: sweep-yaml-not-a-mapping
    area: sweep.yaml
    case: a list instead of a mapping
    sweep: true
    edit: [{file: "{dir}/sweep/sweep.yaml", write: "- 256\n- 256\n"}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/sweep.yaml:1:1", "- 256"]
    expect: "bifurc: {dir}/sweep/sweep.yaml:1:1: document: must be a mapping of keys (got - 256 - 256)"
  - id: sweep-yaml-anchor
    area: sweep.yaml
    case: an anchor and alias (one node under two keys)
    sweep: true
    edit: [{file: "{dir}/sweep/sweep.yaml", write: "image_width_px: &w 256\nimage_height_px: *w\n"}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/sweep.yaml:1:17", image_width_px, anchors]
    expect: "bifurc: {dir}/sweep/sweep.yaml:1:17: image_width_px: anchors (&name) are not supported: write the value out"
  # --- frames.csv ---
  - id: frames-missing
    area: frames.csv
    case: frames.csv missing
    sweep: true
    edit: [{file: "{dir}/sweep/frames.csv", remove: true}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/frames.csv", "sweep.yaml: frames"]
    expect: "bifurc: {dir}/sweep/frames.csv: missing (named by {dir}/sweep/sweep.yaml: frames)"
  - id: frames-empty
    area: frames.csv
    case: frames.csv empty (0 bytes)
    sweep: true
    edit: [{file: "{dir}/sweep/frames.csv", write: ""}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/frames.csv", empty]
    expect: "bifurc: {dir}/sweep/frames.csv: empty file (expected header)"
  - id: frames-no-rows
    area: frames.csv
    case: a sweep with no frames (the header only)
    sweep: true
    edit: [{file: "{dir}/sweep/frames.csv", write: "frame,time_s,px_mm,py_mm,pz_mm,qw,qx,qy,qz,mask,image\n"}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/frames.csv", "no frames"]
    expect: "bifurc: {dir}/sweep/frames.csv: no frames (a header and no rows)"
  - id: frames-wrong-header
    area: frames.csv
    case: a renamed column in the header
    sweep: true
    edit: [{file: "{dir}/sweep/frames.csv", line: 1, replace: ["time_s", "t"]}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/frames.csv:1", "frame,t,px_mm"]
    expect: "bifurc: {dir}/sweep/frames.csv:1: header must be 'frame,time_s,px_mm,py_mm,pz_mm,qw,qx,qy,qz,mask,image', optionally followed by ',doppler' and/or ',force_n' (got 'frame,t,px_mm,py_mm,pz_mm,qw,qx,qy,qz,mask,image')"
  - id: frames-folder
    area: frames.csv
    case: frames.csv is a folder
    sweep: true
    edit: [{file: "{dir}/sweep/frames.csv", mkdir: true}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/frames.csv"]
    expect: "bifurc: {dir}/sweep/frames.csv: is a directory, not a file"
  - id: frames-column-count
    area: frames.csv
    case: a row with an extra column
    sweep: true
    edit: [{file: "{dir}/sweep/frames.csv", line: 3, replace: ["$", ",extra"]}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/frames.csv:3", "got 12"]
    expect: "bifurc: {dir}/sweep/frames.csv:3: expected 11 columns (got 12)"
  - id: frames-not-a-number
    area: frames.csv
    case: a word in a number column
    sweep: true
    edit: [{file: "{dir}/sweep/frames.csv", line: 3, replace: ["^([^,]*),[^,]*,", "$1,soon,"]}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/frames.csv:3", time_s, soon]
    expect: "bifurc: {dir}/sweep/frames.csv:3: time_s: not a number (got 'soon')"
  - id: frames-nan
    area: frames.csv
    case: a NaN position
    sweep: true
    edit: [{file: "{dir}/sweep/frames.csv", line: 4, replace: ["^([^,]*),([^,]*),[^,]*,", "$1,$2,nan,"]}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/frames.csv:4", px_mm, nan]
    expect: "bifurc: {dir}/sweep/frames.csv:4: px_mm: must be finite (got 'nan')"
  - id: frames-inf
    area: frames.csv
    case: an infinite position
    sweep: true
    edit: [{file: "{dir}/sweep/frames.csv", line: 4, replace: ["^([^,]*),([^,]*),([^,]*),[^,]*,", "$1,$2,$3,-inf,"]}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/frames.csv:4", py_mm, "-inf"]
    expect: "bifurc: {dir}/sweep/frames.csv:4: py_mm: must be finite (got '-inf')"
  - id: frames-overflow
    area: frames.csv
    case: a number beyond a double (1e999)
    sweep: true
    edit: [{file: "{dir}/sweep/frames.csv", line: 4, replace: ["^([^,]*),([^,]*),([^,]*),([^,]*),[^,]*,", "$1,$2,$3,$4,1e999,"]}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/frames.csv:4", pz_mm, "1e999"]
    expect: "bifurc: {dir}/sweep/frames.csv:4: pz_mm: must be finite (got '1e999')"
  - id: frames-time-backwards
    area: frames.csv
    case: a time earlier than the row before
    sweep: true
    edit: [{file: "{dir}/sweep/frames.csv", line: 4, replace: ["^([^,]*),[^,]*,", "$1,0.01,"]}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/frames.csv:4", time_s, "0.01"]
    expect: "bifurc: {dir}/sweep/frames.csv:4: time_s: must increase (got 0.01 after 0.0333333333333)"
  - id: frames-time-repeated
    area: frames.csv
    case: two frames at the same time
    sweep: true
    edit: [{file: "{dir}/sweep/frames.csv", line: 3, replace: ["^([^,]*),[^,]*,", "$1,0,"]}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/frames.csv:3", time_s, "got 0 after 0"]
    expect: "bifurc: {dir}/sweep/frames.csv:3: time_s: must increase (got 0 after 0)"
  - id: frames-frame-repeated
    area: frames.csv
    case: a frame number twice
    sweep: true
    edit: [{file: "{dir}/sweep/frames.csv", line: 3, replace: ["^1,", "0,"]}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/frames.csv:3", frame, "got 0 after 0"]
    expect: "bifurc: {dir}/sweep/frames.csv:3: frame: must increase (got 0 after 0)"
  - id: frames-frame-negative
    area: frames.csv
    case: a negative frame number
    sweep: true
    edit: [{file: "{dir}/sweep/frames.csv", line: 2, replace: ["^0,", "-1,"]}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/frames.csv:2", frame, "-1"]
    expect: "bifurc: {dir}/sweep/frames.csv:2: frame: must be a non-negative integer below 2^31 (got '-1')"
  - id: frames-non-unit-quaternion
    area: frames.csv
    case: a probe orientation that is not a unit quaternion
    sweep: true
    edit: [{file: "{dir}/sweep/frames.csv", line: 5, replace: ["0.7071067811865476,", "0.9,"]}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/frames.csv:5", "qw,qx,qy,qz", "norm"]
    expect: "bifurc: {dir}/sweep/frames.csv:5: qw,qx,qy,qz: must be a unit quaternion (got norm 1.14455)"
  - id: frames-mask-empty
    area: frames.csv
    case: a row without a mask path
    sweep: true
    edit: [{file: "{dir}/sweep/frames.csv", line: 3, replace: ["masks/0001.png", ""]}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/frames.csv:3", mask]
    expect: "bifurc: {dir}/sweep/frames.csv:3: mask: empty (every frame needs a mask)"
  # --- masks ---
  - id: mask-missing
    area: mask PNG
    case: a mask file missing
    sweep: true
    edit: [{file: "{dir}/sweep/masks/0003.png", remove: true}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/masks/0003.png", "frame 3"]
    expect: "bifurc: {dir}/sweep/masks/0003.png (frame 3): mask file missing"
  - id: mask-not-an-image
    area: mask PNG
    case: a mask file that is text, not an image
    sweep: true
    edit: [{file: "{dir}/sweep/masks/0002.png", write: "not a picture\n"}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/masks/0002.png", "frame 2"]
    expect: "bifurc: {dir}/sweep/masks/0002.png (frame 2): mask unreadable (not a PNG file)"
  - id: mask-empty-file
    area: mask PNG
    case: a mask file of 0 bytes
    sweep: true
    edit: [{file: "{dir}/sweep/masks/0002.png", write: ""}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/masks/0002.png", "frame 2"]
    expect: "bifurc: {dir}/sweep/masks/0002.png (frame 2): mask unreadable (not a PNG file)"
  - id: mask-folder
    area: mask PNG
    case: a mask path that is a folder
    sweep: true
    edit: [{file: "{dir}/sweep/masks/0002.png", mkdir: true}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/masks/0002.png", "frame 2"]
    expect: "bifurc: {dir}/sweep/masks/0002.png (frame 2): mask unreadable (is a directory, not a file)"
  - id: mask-fifo
    area: mask PNG
    case: a mask path that is a named pipe (nothing will ever be written to it)
    sweep: true
    edit: [{file: "{dir}/sweep/masks/0002.png", fifo: true}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/masks/0002.png", "frame 2"]
    expect: "bifurc: {dir}/sweep/masks/0002.png (frame 2): mask unreadable (not a regular file (a FIFO, socket or device))"
  - id: image-folder
    area: B-mode PNG
    case: an image path that is a folder, for a segmentation backend
    sweep: true
    edit: [{file: "{dir}/sweep/frames.csv", line: 2, replace: [",$", ",masks"]}]
    run: detect {dir}/sweep --set segmentation.backend=classical --out {dir}/out
    names: ["{dir}/sweep/frames.csv", "frame 0", "{dir}/sweep/masks"]
    expect: "bifurc: {dir}/sweep/frames.csv: frame 0: image {dir}/sweep/masks: is a directory, not a file"
  - id: mask-name-too-long
    area: frames.csv
    case: a mask name longer than the system allows for a file name
    sweep: true
    edit: [{file: "{dir}/sweep/frames.csv", replace: ["masks/0003\\.png", "{long}"]}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/{long}", "frame 3"]
    expect: "bifurc: {dir}/sweep/{long} (frame 3): mask unreadable (File name too long)"
  - id: mask-wrong-size
    area: mask PNG
    case: a mask of another size than sweep.yaml says (mismatched sizes)
    sweep: true
    edit: [{file: "{dir}/sweep/masks/0004.png", image: {width: 64, height: 48, type: 8UC1}}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/masks/0004.png", "64x48", "256x256"]
    expect: "bifurc: {dir}/sweep/masks/0004.png (frame 4): mask size 64x48 does not match sweep.yaml image_width_px x image_height_px 256x256"
  - id: mask-colour
    area: mask PNG
    case: a colour (3-channel) mask
    sweep: true
    edit: [{file: "{dir}/sweep/masks/0001.png", image: {width: 256, height: 256, type: 8UC3}}]
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/masks/0001.png", "3 channels"]
    expect: "bifurc: {dir}/sweep/masks/0001.png (frame 1): mask must be single-channel (got 3 channels)"
  - id: mask-wrong-depth
    area: mask PNG
    case: a mask in another format (a 32-bit float TIFF; masks are 8- or 16-bit PNG)
    sweep: true
    edit:
      - {file: "{dir}/sweep/masks/0001.tiff", image: {width: 256, height: 256, type: 32FC1}}
      - {file: "{dir}/sweep/frames.csv", line: 3, replace: ["masks/0001.png", "masks/0001.tiff"]}
    run: detect {dir}/sweep --out {dir}/out
    names: ["{dir}/sweep/masks/0001.tiff", "not a PNG file"]
    expect: "bifurc: {dir}/sweep/masks/0001.tiff (frame 1): mask unreadable (not a PNG file)"
  # --- bifurc detect options ---
  - id: detect-config-missing
    area: detect --config
    case: the config file does not exist
    sweep: true
    run: detect {dir}/sweep --config {dir}/none.yaml --out {dir}/out
    names: ["{dir}/none.yaml"]
    expect: "bifurc: {dir}/none.yaml: cannot open file"
  - id: detect-config-empty
    area: detect --config
    case: an empty config file
    sweep: true
    edit: [{file: "{dir}/c.yaml", write: ""}]
    run: detect {dir}/sweep --config {dir}/c.yaml --out {dir}/out
    names: ["{dir}/c.yaml", empty]
    expect: "bifurc: {dir}/c.yaml: empty file (expected a 'pipeline:' section)"
  - id: detect-config-unknown-section
    area: detect --config
    case: a section other than pipeline
    sweep: true
    edit: [{file: "{dir}/c.yaml", write: "pipeline:\n  delta_s_px: 8\nscan:\n  length_mm: 3\n"}]
    run: detect {dir}/sweep --config {dir}/c.yaml --out {dir}/out
    names: ["{dir}/c.yaml:3:1", scan]
    expect: "bifurc: {dir}/c.yaml:3:1: scan: unknown key (a --config file holds only a 'pipeline' section)"
  - id: detect-config-duplicate-key
    area: detect --config
    case: a pipeline key twice
    sweep: true
    edit: [{file: "{dir}/c.yaml", write: "pipeline:\n  delta_s_px: 8\n  delta_s_px: 9\n"}]
    run: detect {dir}/sweep --config {dir}/c.yaml --out {dir}/out
    names: ["{dir}/c.yaml:3:3", pipeline.delta_s_px, duplicate]
    expect: "bifurc: {dir}/c.yaml:3:3: pipeline.delta_s_px: duplicate key (first at line 2)"
  - id: detect-config-wrong-type
    area: detect --config
    case: a list where a number belongs
    sweep: true
    edit: [{file: "{dir}/c.yaml", write: "pipeline:\n  delta_bd_mm: [1, 2]\n"}]
    run: detect {dir}/sweep --config {dir}/c.yaml --out {dir}/out
    names: ["{dir}/c.yaml:2:16", pipeline.delta_bd_mm, "[1, 2]"]
    expect: "bifurc: {dir}/c.yaml:2:16: pipeline.delta_bd_mm: must be a number (got [1, 2])"
  - id: detect-set-not-pipeline
    area: detect --set
    case: an override outside the pipeline section
    sweep: true
    run: detect {dir}/sweep --set scan.length_mm=3 --out {dir}/out
    names: ["--set scan.length_mm=3"]
    expect: "bifurc: --set scan.length_mm=3: detect takes only pipeline.KEY=VALUE, segmentation.KEY=VALUE and method.KEY=VALUE overrides"
  - id: detect-set-out-of-range
    area: detect --set
    case: a negative distance
    sweep: true
    run: detect {dir}/sweep --set pipeline.delta_bd_mm=-1 --out {dir}/out
    names: ["--set pipeline.delta_bd_mm=-1", pipeline.delta_bd_mm, "got -1"]
    expect: "bifurc: --set pipeline.delta_bd_mm=-1: pipeline.delta_bd_mm: must be in (0, 1000] (got -1)"
  - id: detect-set-no-value
    area: detect --set
    case: an override without `=`
    sweep: true
    run: detect {dir}/sweep --set pipeline.delta_bd_mm --out {dir}/out
    names: ["--set pipeline.delta_bd_mm"]
    expect: "bifurc: --set pipeline.delta_bd_mm: expected KEY=VALUE (e.g. pipeline.delta_n_px=4)"
  - id: detect-preset-unknown
    area: detect --preset
    case: a preset that does not exist
    sweep: true
    stale: false
    run: detect {dir}/sweep --preset cows --out {dir}/out
    names: ["--preset", cows]
    expect: "bifurc: --preset: cows not in {pigs,phantom,pig4} (see bifurc --help)"
  - id: detect-match-mm-negative
    area: detect --match-mm
    case: a negative match distance
    sweep: true
    stale: false
    run: detect {dir}/sweep --match-mm -3 --out {dir}/out
    names: ["--match-mm", "-3"]
    expect: "bifurc: --match-mm: must be a positive number of millimetres (got -3) (see bifurc --help)"
  - id: detect-out-is-a-file
    area: detect --out
    case: the output folder is a file
    sweep: true
    edit: [{file: "{dir}/file", write: "x\n"}]
    out: "{dir}/file"
    stale: false
    run: detect {dir}/sweep --out {dir}/file
    names: ["--out {dir}/file"]
    expect: "bifurc: --out {dir}/file: exists and is not a directory"
  - id: detect-out-cannot-be-created
    area: detect --out
    case: an output folder that cannot be written (a path through a file)
    sweep: true
    edit: [{file: "{dir}/file", write: "x\n"}]
    out: "{dir}/file/out"
    stale: false
    run: detect {dir}/sweep --out {dir}/file/out
    names: ["--out {dir}/file/out"]
    expect: "bifurc: --out {dir}/file/out: cannot create directory: Not a directory"
  # --- ground_truth.json (detect --truth) ---
  - id: truth-missing
    area: ground_truth.json
    case: the truth file does not exist
    sweep: true
    run: detect {dir}/sweep --truth {dir}/none.json --out {dir}/out
    names: ["{dir}/none.json"]
    expect: "bifurc: {dir}/none.json: cannot open file"
  - id: truth-empty
    area: ground_truth.json
    case: an empty truth file
    sweep: true
    edit: [{file: "{dir}/t.json", write: ""}]
    run: detect {dir}/sweep --truth {dir}/t.json --out {dir}/out
    names: ["{dir}/t.json", empty]
    expect: "bifurc: {dir}/t.json: empty file (expected ground-truth JSON)"
  - id: truth-syntax
    area: ground_truth.json
    case: invalid JSON (a trailing comma)
    sweep: true
    edit: [{file: "{dir}/t.json", write: "{\"bifurcations\": [],}\n"}]
    run: detect {dir}/sweep --truth {dir}/t.json --out {dir}/out
    names: ["{dir}/t.json", "line 1, column 21"]
    expect: "bifurc: {dir}/t.json: invalid JSON: [json.exception.parse_error.101] parse error at line 1, column 21: syntax error while parsing object key - unexpected '}'; expected string literal"
  - id: truth-wrong-size
    area: ground_truth.json
    case: a carina of 2 coordinates
    sweep: true
    edit: [{file: "{dir}/t.json", write: "{\"bifurcations\": [{\"carina_mm\": [1, 2], \"junction_mm\": [0, 0, 0]}]}\n"}]
    run: detect {dir}/sweep --truth {dir}/t.json --out {dir}/out
    names: ["{dir}/t.json", "bifurcations[0].carina_mm", "[1,2]"]
    expect: "bifurc: {dir}/t.json: bifurcations[0].carina_mm: must be a list of 3 numbers (mm) (got [1,2])"
  - id: truth-wrong-type
    area: ground_truth.json
    case: a coordinate that is a string
    sweep: true
    edit: [{file: "{dir}/t.json", write: "{\"bifurcations\": [{\"carina_mm\": [1, \"2\", 3], \"junction_mm\": [0, 0, 0]}]}\n"}]
    run: detect {dir}/sweep --truth {dir}/t.json --out {dir}/out
    names: ["{dir}/t.json", "bifurcations[0].carina_mm[1]", "\"2\""]
    expect: "bifurc: {dir}/t.json: bifurcations[0].carina_mm[1]: must be a number (got \"2\")"
  - id: truth-duplicate-key
    area: ground_truth.json
    case: a key twice in one object (nlohmann would keep the last)
    sweep: true
    edit: [{file: "{dir}/t.json", write: "{\"bifurcations\": [{\"carina_mm\": [0, 65, -20], \"carina_mm\": [0, 60, -20], \"junction_mm\": [0, 60, -20]}]}\n"}]
    run: detect {dir}/sweep --truth {dir}/t.json --out {dir}/out
    names: ["{dir}/t.json", "bifurcations[0].carina_mm", duplicate]
    expect: "bifurc: {dir}/t.json: bifurcations[0].carina_mm: duplicate key"
  - id: truth-number-overflow
    area: ground_truth.json
    case: a number beyond a double (1e999)
    sweep: true
    edit: [{file: "{dir}/t.json", write: "{\"bifurcations\": [{\"carina_mm\": [0, 1e999, -20], \"junction_mm\": [0, 60, -20]}]}\n"}]
    run: detect {dir}/sweep --truth {dir}/t.json --out {dir}/out
    names: ["{dir}/t.json", "1e999"]
    expect: "bifurc: {dir}/t.json: invalid JSON: [json.exception.out_of_range.406] number overflow parsing '1e999'"
  - id: truth-non-unit-quaternion
    area: ground_truth.json
    case: an X_WL rotation that is not a unit quaternion
    sweep: true
    edit: [{file: "{dir}/t.json", write: "{\"bifurcations\": [], \"X_WL\": {\"translation_mm\": [0, 0, 0], \"rotation_wxyz\": [1, 0, 0.5, 0]}}\n"}]
    run: detect {dir}/sweep --truth {dir}/t.json --out {dir}/out
    names: ["{dir}/t.json", "X_WL.rotation_wxyz", "1.118"]
    expect: "bifurc: {dir}/t.json: X_WL.rotation_wxyz: must be a unit quaternion (norm 1.118034)"
  - id: truth-unknown-target
    area: ground_truth.json
    case: a target that names no bifurcation of the file
    sweep: true
    edit: [{file: "{dir}/t.json", write: "{\"target\": \"aortic\", \"bifurcations\": [{\"name\": \"femoral\", \"carina_mm\": [0, 65, -20], \"junction_mm\": [0, 60, -20]}]}\n"}]
    run: detect {dir}/sweep --truth {dir}/t.json --out {dir}/out
    names: ["{dir}/t.json", target, aortic]
    expect: "bifurc: {dir}/t.json: target: names no bifurcation of the file (got aortic)"
  - id: truth-range-order
    area: ground_truth.json
    case: an insertion range whose near end is beyond its far end
    sweep: true
    edit: [{file: "{dir}/t.json", write: "{\"bifurcations\": [], \"insertion\": {\"reference\": \"carina\", \"range_mm\": [50, 20], \"samples\": []}}\n"}]
    run: detect {dir}/sweep --truth {dir}/t.json --out {dir}/out
    names: ["{dir}/t.json", insertion.range_mm, "[50,20]"]
    expect: "bifurc: {dir}/t.json: insertion.range_mm: must satisfy 0 <= near < far (got [50,20])"
  # --- scenarios (bifurc run, export, phantom, scan, render) ---
  - id: scenario-missing
    area: scenario
    case: the scenario file does not exist
    run: run {dir}/none.yaml --out {dir}/out
    names: ["{dir}/none.yaml"]
    expect: "bifurc: {dir}/none.yaml: cannot open file"
  - id: scenario-empty
    area: scenario
    case: an empty scenario file
    edit: [{file: "{dir}/s.yaml", write: ""}]
    run: run {dir}/s.yaml --out {dir}/out
    names: ["{dir}/s.yaml", empty]
    expect: "bifurc: {dir}/s.yaml: empty file (a scenario names at least one section; {} keeps every default)"
  - id: scenario-unreadable
    area: scenario
    case: the scenario path is a folder
    edit: [{file: "{dir}/s.yaml", mkdir: true}]
    run: run {dir}/s.yaml --out {dir}/out
    names: ["{dir}/s.yaml"]
    expect: "bifurc: {dir}/s.yaml: is a directory, not a file"
  - id: scenario-syntax
    area: scenario
    case: a tab used for indentation
    edit: [{file: "{dir}/s.yaml", write: "scan:\n\tlength_mm: 30\n"}]
    run: run {dir}/s.yaml --out {dir}/out
    names: ["{dir}/s.yaml:2:"]
    expect: "bifurc: {dir}/s.yaml:2:11: invalid YAML: illegal map value"
  - id: scenario-unknown-section
    area: scenario
    case: a misspelt section
    edit: [{file: "{dir}/s.yaml", write: "seed: 2\nscna:\n  length_mm: 30\n"}]
    run: run {dir}/s.yaml --out {dir}/out
    names: ["{dir}/s.yaml:2:1", scna]
    expect: "bifurc: {dir}/s.yaml:2:1: scna: unknown key (known keys here: seed, pipeline, phantom, robot, scan, render, probe, ultrasound, segmentation, method, scoring, calibration, needle)"
  - id: scenario-duplicate-section
    area: scenario
    case: a section twice (the second would replace the first)
    edit: [{file: "{dir}/s.yaml", write: "scan:\n  length_mm: 30\nprobe:\n  depth_mm: 40\nscan:\n  speed_mm_s: 20\n"}]
    run: run {dir}/s.yaml --out {dir}/out
    names: ["{dir}/s.yaml:5:1", scan, duplicate]
    expect: "bifurc: {dir}/s.yaml:5:1: scan: duplicate key (first at line 1)"
  - id: scenario-duplicate-key
    area: scenario
    case: a key twice in a section
    edit: [{file: "{dir}/s.yaml", write: "pipeline:\n  preset: phantom\n  delta_s_px: 8\n  preset: pigs\n"}]
    run: run {dir}/s.yaml --out {dir}/out
    names: ["{dir}/s.yaml:4:3", pipeline.preset, duplicate]
    expect: "bifurc: {dir}/s.yaml:4:3: pipeline.preset: duplicate key (first at line 2)"
  - id: scenario-wrong-type
    area: scenario
    case: a string where a bool belongs
    edit: [{file: "{dir}/s.yaml", write: "render:\n  video: maybe\n"}]
    run: run {dir}/s.yaml --out {dir}/out
    names: ["{dir}/s.yaml:2:10", render.video, maybe]
    expect: "bifurc: {dir}/s.yaml:2:10: render.video: must be true or false (got 'maybe')"
  - id: scenario-nan
    area: scenario
    case: a NaN speed
    edit: [{file: "{dir}/s.yaml", write: "scan:\n  speed_mm_s: .NaN\n"}]
    run: run {dir}/s.yaml --out {dir}/out
    names: ["{dir}/s.yaml:2:15", scan.speed_mm_s, ".NaN"]
    expect: "bifurc: {dir}/s.yaml:2:15: scan.speed_mm_s: must be finite (got '.NaN')"
  - id: scenario-inf
    area: scenario
    case: an infinite depth through --set
    run: run scenarios/default.yaml --set probe.depth_mm=.inf --out {dir}/out
    names: ["--set probe.depth_mm=.inf", probe.depth_mm, ".inf"]
    expect: "bifurc: --set probe.depth_mm=.inf: probe.depth_mm: must be finite (got '.inf')"
  - id: scenario-not-a-mapping
    area: scenario
    case: a scalar instead of a mapping of sections
    edit: [{file: "{dir}/s.yaml", write: "default\n"}]
    run: run {dir}/s.yaml --out {dir}/out
    names: ["{dir}/s.yaml"]
    expect: "bifurc: {dir}/s.yaml: a scenario must be a mapping of sections"
  - id: scenario-seed-negative
    area: scenario
    case: a negative seed
    run: run scenarios/default.yaml --set seed=-1 --out {dir}/out
    names: ["--set seed=-1", seed, "-1"]
    expect: "bifurc: --set seed=-1: seed: must be in [0, 9007199254740992] (got -1)"
  - id: scenario-seed-too-large
    area: scenario
    case: a seed beyond 2^53 (exact in a double, so JSON and sweep specs carry it)
    run: run scenarios/default.yaml --set seed=9007199254740993 --out {dir}/out
    names: ["--set seed=9007199254740993", seed, "9007199254740992"]
    expect: "bifurc: --set seed=9007199254740993: seed: must be in [0, 9007199254740992] (got 9007199254740993)"
  - id: scenario-seed-beyond-64-bits
    area: scenario
    case: a seed beyond 64 bits
    run: run scenarios/default.yaml --set seed=18446744073709551616 --out {dir}/out
    names: ["--set seed=18446744073709551616", seed]
    expect: "bifurc: --set seed=18446744073709551616: seed: must be in [0, 9007199254740992] (got 18446744073709551616)"
  - id: scenario-scan-longer-than-a-leg
    area: scenario
    case: a 100 m scan (refused before anything is simulated; a leg is under 1 m)
    run: run scenarios/default.yaml --set scan.length_mm=100000 --out {dir}/out
    names: ["--set scan.length_mm=100000", scan.length_mm, "100000", "1000"]
    expect: "bifurc: --set scan.length_mm=100000: scan.length_mm: must be in (0, 1000] (got 100000)"
  - id: scenario-sweep-frames-beyond-memory
    area: scenario
    case: every key in range, but the sweep's frames would not fit in memory
    run: run scenarios/default.yaml --set scan.length_mm=1000 --set scan.speed_mm_s=2 --out {dir}/out
    names: ["--set scan.length_mm=1000", scan.length_mm, "3.66 GiB", "1000"]
    expect: "bifurc: --set scan.length_mm=1000: scan.length_mm: the sweep's 15001 frames of 256 x 256 px need 3.66 GiB in memory, more than 2 GiB; shorten the sweep, scan faster, or lower the frame rate or image size (got 1000)"
  - id: scenario-set-unknown-key
    area: scenario --set
    case: an override of a key that does not exist
    run: phantom scenarios/default.yaml --set phantom.artery.colour=red --out {dir}/out
    names: ["--set phantom.artery.colour=red", phantom.artery.colour]
    expect: "bifurc: --set phantom.artery.colour=red: phantom.artery.colour: unknown key (known keys here: cfa_diameter_mm, aspect_ratio, cfa_depth_mm, cfa_slope_deg, cfa_length_mm, sfa_diameter_ratio, pfa_diameter_ratio, sfa_angle_deg, pfa_angle_deg, sfa_azimuth_deg, pfa_azimuth_deg, pfa_length_mm)"
  - id: scenario-set-into-scalar
    area: scenario --set
    case: an override below a key that is not a section
    run: run scenarios/default.yaml --set seed.x=1 --out {dir}/out
    names: ["--set seed.x=1", seed]
    expect: "bifurc: --set seed.x=1: 'seed' is not a mapping"
  - id: scenario-set-empty-segment
    area: scenario --set
    case: an override with an empty key segment
    run: run scenarios/default.yaml --set scan..length_mm=3 --out {dir}/out
    names: ["--set scan..length_mm=3", "scan..length_mm"]
    expect: "bifurc: --set scan..length_mm=3: empty key segment in 'scan..length_mm'"
  - id: export-out-of-range
    area: bifurc export
    case: a negative imaging depth
    run: export scenarios/default.yaml --set probe.depth_mm=-5 --out {dir}/out
    names: ["--set probe.depth_mm=-5", probe.depth_mm, "-5"]
    expect: "bifurc: --set probe.depth_mm=-5: probe.depth_mm: must be in (0, 300] (got -5)"
  - id: run-backend-unknown
    area: bifurc run
    case: a segmentation backend that does not exist
    run: run scenarios/default.yaml --set segmentation.backend=cnn --out {dir}/out
    names: ["--set segmentation.backend=cnn", segmentation.backend, cnn]
    expect: "bifurc: --set segmentation.backend=cnn: segmentation.backend: must be one of oracle | degraded | classical | learned | command | python (got cnn)"
  - id: run-save-unknown
    area: bifurc run
    case: an unknown --save item
    run: run scenarios/default.yaml --save images,videos --out {dir}/out
    names: ["--save videos"]
    expect: "bifurc: --save videos: must be a list of images | masks | segmentation | plus | slicer | doppler | needle"
  - id: run-faults-without-robot
    area: bifurc run
    case: robot faults on a straight sweep
    run: run scenarios/default.yaml --set scan.faults.pose_delay_ms=10 --out {dir}/out
    names: [scan.faults, scan.poses]
    expect: "bifurc: scan.faults: faults act on the robot's recording; set scan.poses: robot (got scan.poses: straight with a fault set)"
  - id: run-anatomy-cannot-be-drawn
    area: bifurc run
    case: a scenario whose anatomy cannot be drawn (CFA longer than the leg)
    run: run scenarios/default.yaml --set phantom.artery.cfa_length_mm.sd=0 --set phantom.artery.cfa_length_mm.mean=140 --set phantom.artery.cfa_length_mm.max=140 --out {dir}/out
    names: [phantom.artery.cfa_length_mm, "140"]
    expect: "bifurc: phantom: no feasible anatomy in 200 draws of seed 1; the last: phantom.artery.cfa_length_mm: the bifurcation lies beyond geometry.distal_extent_mm = 110 mm (got 140)"
  - id: phantom-anatomy-cannot-be-drawn
    area: bifurc phantom
    case: a scenario whose anatomy cannot be drawn (veins through the artery)
    run: phantom scenarios/default.yaml --set phantom.vein.medial_offset_mm.sd=0 --set phantom.vein.medial_offset_mm.mean=0 --set phantom.vein.medial_offset_mm.min=0 --out {dir}/out
    names: [phantom.vein.medial_offset_mm]
    expect: "bifurc: phantom: no feasible anatomy in 200 draws of seed 1; the last: phantom.vein.medial_offset_mm: the arterial and venous lumen walls come -4.794 mm close at y_L = 36.09 mm, less than geometry.min_vessel_gap_mm = 0.1 (got 0)"
  - id: scan-unreachable-pose
    area: bifurc scan
    case: an unreachable robot pose (the leg 2 m from the robot)
    run: scan scenarios/robot.yaml --set "robot.leg.origin_in_base_mm=[-2000, 0, 0]" --out {dir}/out
    names: ["UR3e cannot reach", robot.leg.origin_in_base_mm]
    expect: "bifurc: scan: the UR3e cannot reach the approach (above the start) pose: face centre at p_W = (-2007.5, 0.0, 40.0) mm, p_L = (0.0, -7.5, 40.0) mm (IK residual 2.02e+03 mm, 120 deg); move robot.leg.origin_in_base_mm or scan.start_in_L_mm"
  - id: export-robot-unreachable-pose
    area: bifurc export --robot
    case: an unreachable robot pose (the leg 2 m from the robot)
    run: export scenarios/robot.yaml --robot --set "robot.leg.origin_in_base_mm=[-2000, 0, 0]" --out {dir}/out
    names: ["UR3e cannot reach", robot.leg.origin_in_base_mm]
    expect: "bifurc: scan: the UR3e cannot reach the approach (above the start) pose: face centre at p_W = (-2007.5, 0.0, 40.0) mm, p_L = (0.0, -7.5, 40.0) mm (IK residual 2.02e+03 mm, 120 deg); move robot.leg.origin_in_base_mm or scan.start_in_L_mm"
  - id: needle-angle-out-of-range
    area: needle
    case: a guide angle steeper than the flange guide allows
    run: run {src}/scenarios/default.yaml --set needle.guide_angle_deg=80 --out {dir}/out
    names: ["--set needle.guide_angle_deg=80", needle.guide_angle_deg, "80"]
    expect: "bifurc: --set needle.guide_angle_deg=80: needle.guide_angle_deg: must be in [20, 70] (got 80)"
  - id: needle-gauge-too-wide
    area: needle
    case: a 13 G needle (wider than any vascular access needle in ISO 9626)
    run: run {src}/scenarios/default.yaml --set needle.gauge=13 --out {dir}/out
    names: ["--set needle.gauge=13", needle.gauge, "13"]
    expect: "bifurc: --set needle.gauge=13: needle.gauge: must be in [14, 27] (got 13)"
  - id: needle-gauge-too-fine
    area: needle
    case: a 28 G needle
    run: run {src}/scenarios/default.yaml --set needle.gauge=28 --out {dir}/out
    names: ["--set needle.gauge=28", needle.gauge, "28"]
    expect: "bifurc: --set needle.gauge=28: needle.gauge: must be in [14, 27] (got 28)"
  - id: needle-guide-radius-out-of-range
    area: needle
    case: a needle guide wider than a flange guide is (robot sweeps' insertion check)
    run: run {src}/scenarios/robot.yaml --set needle.guide_radius_mm=40 --out {dir}/out
    names: ["--set needle.guide_radius_mm=40", needle.guide_radius_mm, "40"]
    expect: "bifurc: --set needle.guide_radius_mm=40: needle.guide_radius_mm: must be in [1, 30] (got 40)"
  - id: needle-in-plane-antegrade
    area: needle
    case: an antegrade needle in plane (antegrade is a way of pointing an out-of-plane needle)
    run: run {src}/scenarios/default.yaml --set needle.approach=in_plane --set needle.direction=antegrade --out {dir}/out
    names: [needle.direction, needle.approach, out_of_plane]
    expect: "bifurc: needle.direction: antegrade points an out-of-plane needle caudally, which needle.approach: in_plane does not have (it enters from the image's side); set needle.approach: out_of_plane or needle.direction: retrograde"
  - id: render-size-out-of-range
    area: bifurc render
    case: a render width of 0
    run: render scenarios/robot.yaml --set render.width_px=0 --out {dir}/out
    names: ["--set render.width_px=0", render.width_px]
    expect: "bifurc: --set render.width_px=0: render.width_px: must be in [16, 4096] (got 0)"
  - id: run-out-cannot-be-created
    area: bifurc run --out
    case: an output folder that cannot be written (a path through a file)
    edit: [{file: "{dir}/file", write: "x\n"}]
    out: "{dir}/file/out"
    stale: false
    run: run scenarios/default.yaml --out {dir}/file/out
    names: ["--out {dir}/file/out"]
    expect: "bifurc: --out {dir}/file/out: cannot create directory: Not a directory"
  - id: export-out-cannot-be-created
    area: bifurc export --out
    case: an output folder that cannot be written (a path through a file)
    edit: [{file: "{dir}/file", write: "x\n"}]
    out: "{dir}/file/out"
    stale: false
    run: export scenarios/default.yaml --out {dir}/file/out
    names: ["--out {dir}/file/out"]
    expect: "bifurc: --out {dir}/file/out: cannot create directory: Not a directory"
  - id: phantom-out-cannot-be-created
    area: bifurc phantom --out
    case: an output folder that cannot be written (a path through a file)
    edit: [{file: "{dir}/file", write: "x\n"}]
    out: "{dir}/file/out"
    stale: false
    run: phantom scenarios/default.yaml --out {dir}/file/out
    names: ["--out {dir}/file/out"]
    expect: "bifurc: --out {dir}/file/out: cannot create directory: Not a directory"
  - id: scan-out-cannot-be-created
    area: bifurc scan --out
    case: an output folder that cannot be written (a path through a file)
    edit: [{file: "{dir}/file", write: "x\n"}]
    out: "{dir}/file/out"
    stale: false
    run: scan scenarios/robot.yaml --out {dir}/file/out
    names: ["--out {dir}/file/out"]
    expect: "bifurc: --out {dir}/file/out: cannot create directory: Not a directory"
  - id: render-out-cannot-be-created
    area: bifurc render --out
    case: an output folder that cannot be written (a path through a file)
    edit: [{file: "{dir}/file", write: "x\n"}]
    out: "{dir}/file/out"
    stale: false
    run: render scenarios/robot.yaml --out {dir}/file/out
    names: ["--out {dir}/file/out"]
    expect: "bifurc: --out {dir}/file/out: cannot create directory: Not a directory"
  # --- suites and baselines (bifurc suite) ---
  - id: suite-missing
    area: suite
    case: the suite file does not exist
    run: suite {dir}/none.yaml --out {dir}/out
    names: ["{dir}/none.yaml"]
    expect: "bifurc: {dir}/none.yaml: cannot open file"
  - id: suite-empty
    area: suite
    case: an empty suite file
    edit: [{file: "{dir}/suite.yaml", write: ""}]
    run: suite {dir}/suite.yaml --out {dir}/out
    names: ["{dir}/suite.yaml", empty]
    expect: "bifurc: {dir}/suite.yaml: empty file (expected a suite: name, runs)"
  - id: suite-unknown-key
    area: suite
    case: an unknown top-level key
    edit: [{file: "{dir}/suite.yaml", write: "name: s\nruns:\n  - scenario: {src}/scenarios/default.yaml\nowner: me\n"}]
    run: suite {dir}/suite.yaml --out {dir}/out
    names: ["{dir}/suite.yaml:4:1", owner]
    expect: "bifurc: {dir}/suite.yaml:4:1: owner: unknown key (a suite has name, description, runs, tolerances) (got owner)"
  - id: suite-no-runs
    area: suite
    case: an empty run list
    edit: [{file: "{dir}/suite.yaml", write: "name: s\nruns: []\n"}]
    run: suite {dir}/suite.yaml --out {dir}/out
    names: ["{dir}/suite.yaml:2:7", runs]
    expect: "bifurc: {dir}/suite.yaml:2:7: runs: must be a non-empty list (got [])"
  - id: suite-scenario-missing
    area: suite
    case: a run's scenario file does not exist
    edit: [{file: "{dir}/suite.yaml", write: "name: s\nruns:\n  - scenario: gone.yaml\n"}]
    run: suite {dir}/suite.yaml --out {dir}/out
    names: ["{dir}/suite.yaml:3:15", "runs[0].scenario", "gone.yaml"]
    expect: "bifurc: {dir}/suite.yaml:3:15: runs[0].scenario: file not found: {dir}/gone.yaml (got gone.yaml)"
  - id: suite-bad-seeds
    area: suite
    case: a seed range that runs backwards
    edit: [{file: "{dir}/suite.yaml", write: "name: s\nruns:\n  - scenario: {src}/scenarios/default.yaml\n    seeds: 5..2\n"}]
    run: suite {dir}/suite.yaml --out {dir}/out
    names: ["{dir}/suite.yaml:4:12", "runs[0].seeds", "5..2"]
    expect: "bifurc: {dir}/suite.yaml:4:12: runs[0].seeds: must be a range A..B with A <= B (at most 100000 seeds) (got 5..2)"
  - id: suite-seed-too-large
    area: suite
    case: a seed beyond 64 bits
    edit: [{file: "{dir}/suite.yaml", write: "name: s\nruns:\n  - scenario: {src}/scenarios/default.yaml\n    seeds: [99999999999999999999]\n"}]
    run: suite {dir}/suite.yaml --out {dir}/out
    names: ["{dir}/suite.yaml:4:13", "runs[0].seeds", "99999999999999999999"]
    expect: "bifurc: {dir}/suite.yaml:4:13: runs[0].seeds: must be integers in [0, 2^64): N, [N, M, ...] or \"A..B\" (got 99999999999999999999)"
  - id: suite-duplicate-run
    area: suite
    case: the same run twice
    edit: [{file: "{dir}/suite.yaml", write: "name: s\nruns:\n  - scenario: {src}/scenarios/default.yaml\n  - scenario: {src}/scenarios/default.yaml\n"}]
    run: suite {dir}/suite.yaml --out {dir}/out
    names: ["{dir}/suite.yaml:4:5", "runs[1]", "default/seed1"]
    expect: "bifurc: {dir}/suite.yaml:4:5: runs[1]: run default/seed1 appears twice (give one of them a different label) (got scenario: {src}/scenarios/default.yaml)"
  - id: suite-duplicate-key
    area: suite
    case: a key twice in a run
    edit: [{file: "{dir}/suite.yaml", write: "name: s\nruns:\n  - scenario: {src}/scenarios/default.yaml\n    seeds: 1\n    seeds: 2\n"}]
    run: suite {dir}/suite.yaml --out {dir}/out
    names: ["{dir}/suite.yaml:5:5", "runs[0].seeds", duplicate]
    expect: "bifurc: {dir}/suite.yaml:5:5: runs[0].seeds: duplicate key (first at line 4)"
  - id: suite-run-bad-value
    area: suite
    case: a run whose override is out of range
    edit: [{file: "{dir}/suite.yaml", write: "name: s\nruns:\n  - scenario: {src}/scenarios/default.yaml\n    set: {scan.speed_mm_s: -3}\n"}]
    run: suite {dir}/suite.yaml --out {dir}/out
    names: ["scan.speed_mm_s", "-3"]
    expect: "bifurc: --set scan.speed_mm_s=-3: scan.speed_mm_s: must be in (0, 1000] (got -3)"
  - id: suite-tolerance-unknown
    area: suite
    case: a tolerance for a metric that does not exist
    edit: [{file: "{dir}/suite.yaml", write: "name: s\nruns:\n  - scenario: {src}/scenarios/default.yaml\ntolerances:\n  speed: 1\n"}]
    run: suite {dir}/suite.yaml --out {dir}/out
    names: ["{dir}/suite.yaml:5:3", tolerances.speed]
    expect: "bifurc: {dir}/suite.yaml:5:3: tolerances.speed: unknown metric, must be one of target_error_mean_mm | target_error_median_mm | target_error_p90_mm | target_found_rate | success_rate | false_positives_per_scan | insertion_hit_rate | mean_iou | cannulation_success_rate | unknown_cause_share | run_target_error_mm | run_false_positives (got speed)"
  - id: suite-tolerance-negative
    area: suite
    case: a negative tolerance
    edit: [{file: "{dir}/suite.yaml", write: "name: s\nruns:\n  - scenario: {src}/scenarios/default.yaml\ntolerances:\n  mean_iou: -0.1\n"}]
    run: suite {dir}/suite.yaml --out {dir}/out
    names: ["{dir}/suite.yaml:5:13", tolerances.mean_iou, "-0.1"]
    expect: "bifurc: {dir}/suite.yaml:5:13: tolerances.mean_iou: must be >= 0 (got -0.1)"
  - id: baseline-missing
    area: suite --baseline
    case: the baseline file does not exist
    run: suite scenarios/suites/regression.yaml --baseline {dir}/none.json --out {dir}/out
    names: ["{dir}/none.json"]
    expect: "bifurc: {dir}/none.json: cannot open file"
  - id: baseline-empty
    area: suite --baseline
    case: an empty baseline file
    edit: [{file: "{dir}/b.json", write: ""}]
    run: suite scenarios/suites/regression.yaml --baseline {dir}/b.json --out {dir}/out
    names: ["{dir}/b.json", empty]
    expect: "bifurc: {dir}/b.json: empty file (expected a suite baseline: suite, aggregate, runs)"
  - id: baseline-syntax
    area: suite --baseline
    case: invalid JSON
    edit: [{file: "{dir}/b.json", write: "{\"suite\": regression}\n"}]
    run: suite scenarios/suites/regression.yaml --baseline {dir}/b.json --out {dir}/out
    names: ["{dir}/b.json", "line 1"]
    expect: "bifurc: {dir}/b.json: invalid JSON: [json.exception.parse_error.101] parse error at line 1, column 11: syntax error while parsing value - invalid literal; last read: '\"suite\": r'"
  - id: baseline-other-suite
    area: suite --baseline
    case: the baseline of another suite
    edit: [{file: "{dir}/b.json", write: "{\"suite\": \"nightly\", \"aggregate\": {}, \"runs\": {}}\n"}]
    run: suite scenarios/suites/regression.yaml --baseline {dir}/b.json --out {dir}/out
    names: ["{dir}/b.json", suite, nightly]
    expect: "bifurc: {dir}/b.json: suite: is the baseline of suite 'nightly', not 'regression' (scenarios/suites/regression.yaml)"
  - id: baseline-wrong-type
    area: suite --baseline
    case: an aggregate metric that is a string
    edit:
      - {file: "{dir}/b.json", copy: "{src}/scenarios/suites/regression.baseline.json"}
      - {file: "{dir}/b.json", replace: ["\"mean_iou\": [0-9.e-]+", "\"mean_iou\": \"high\""]}
    run: suite scenarios/suites/regression.yaml --baseline {dir}/b.json --out {dir}/out
    names: ["{dir}/b.json", aggregate.mean_iou, high]
    expect: "bifurc: {dir}/b.json: aggregate.mean_iou: must be a number or null (got \"high\")"
  - id: baseline-update-without-file
    area: suite --update-baseline
    case: --update-baseline without --baseline
    run: suite scenarios/suites/regression.yaml --update-baseline --out {dir}/out
    names: ["--update-baseline", "--baseline"]
    expect: "bifurc: --update-baseline: needs --baseline FILE to write"
  - id: suite-out-cannot-be-created
    area: bifurc suite --out
    case: an output folder that cannot be written (a path through a file)
    edit:
      - {file: "{dir}/file", write: "x\n"}
      - {file: "{dir}/suite.yaml", write: "name: s\nruns:\n  - scenario: {src}/scenarios/default.yaml\n"}
    out: "{dir}/file/out"
    stale: false
    run: suite {dir}/suite.yaml --out {dir}/file/out
    names: ["--out {dir}/file/out"]
    expect: "bifurc: --out {dir}/file/out: cannot create directory: Not a directory"
  # --- tubes, keys, the command line ---
  - id: tubes-scene-unknown
    area: bifurc tubes
    case: a scene that does not exist
    stale: false
    run: tubes --scene x --out {dir}/out
    names: ["--scene", "x"]
    expect: "bifurc: --scene: x not in {y,y_vein,parallel} (see bifurc --help)"
  - id: tubes-frames-out-of-range
    area: bifurc tubes
    case: one frame (at least 2)
    stale: false
    run: tubes --frames 1 --out {dir}/out
    names: ["--frames", "1"]
    expect: "bifurc: --frames: Value 1 not in range 2 to 100000 (see bifurc --help)"
  - id: tubes-out-cannot-be-created
    area: bifurc tubes --out
    case: an output folder that cannot be written (a path through a file)
    edit: [{file: "{dir}/file", write: "x\n"}]
    out: "{dir}/file/out"
    stale: false
    run: tubes --out {dir}/file/out
    names: ["--out {dir}/file/out"]
    expect: "bifurc: --out {dir}/file/out: cannot create directory: Not a directory"
  - id: keys-unknown-section
    area: bifurc keys
    case: a section that does not exist
    stale: false
    run: keys pipline
    names: [pipline]
    expect: "bifurc: keys pipline: no such section"
  - id: cli-unknown-command
    area: command line
    case: a command that does not exist
    stale: false
    run: analyse {dir}/sweep
    names: [analyse]
    expect: "bifurc: analyse: unknown command (commands: detect, tubes, keys, export, phantom, scan, render, run, calibrate, suite, dataset, sweep, merge, report, cache, score)"
  - id: cli-missing-out
    area: command line
    case: --out missing
    stale: false
    run: run scenarios/default.yaml
    names: ["--out"]
    expect: "bifurc: --out is required (see bifurc --help)"
  - id: cli-unknown-option
    area: command line
    case: an option the command does not have
    stale: false
    run: detect {dir}/sweep --out {dir}/out --fast
    names: ["--fast"]
    expect: "bifurc: The following argument was not expected: --fast (see bifurc --help)"
  - id: cli-jobs-not-a-number
    area: command line
    case: a thread count that is not a number
    stale: false
    run: run scenarios/default.yaml --jobs many --out {dir}/out
    names: ["--jobs", many]
    expect: "bifurc: --jobs: Value many not in range 0 to 1024 (see bifurc --help)"
  # --- report.html of an existing folder (bifurc report) ---
  - id: report-folder-missing
    area: bifurc report
    case: the folder does not exist
    stale: false
    run: report {dir}/nothing
    names: ["{dir}/nothing"]
    expect: "bifurc: {dir}/nothing: no such folder"
  - id: report-no-result
    area: bifurc report
    case: a folder without result.json (no result, or a run still going)
    stale: false
    edit: [{file: "{dir}/empty", mkdir: true}]
    run: report {dir}/empty
    names: ["{dir}/empty", result.json]
    expect: "bifurc: {dir}/empty: not a bifurc output folder (no result.json; a run that failed or is still running has none)"
  - id: report-other-command
    area: bifurc report
    case: the folder of a command that has no page (export)
    stale: false
    edit: [{file: "{dir}/exported/result.json", write: "{\"command\": \"export\"}\n"}]
    run: report {dir}/exported
    names: ["{dir}/exported", export]
    expect: "bifurc: {dir}/exported: a `bifurc export` folder; report.html is written for run, suite and sweep folders"
  - id: report-run-missing-file
    area: bifurc report
    case: a run folder without tracks.csv
    stale: false
    edit: [{file: "{dir}/run/result.json", write: "{\"command\": \"run\", \"metrics\": {}}\n"}]
    run: report {dir}/run
    names: ["{dir}/run/tracks.csv"]
    expect: "bifurc: {dir}/run/tracks.csv: cannot open file"
  - id: sweep-save-runs-shard
    area: sweep --save-runs
    case: saving runs from one shard of a sweep
    stale: false
    run: sweep scenarios/default.yaml --param pipeline.delta_bd_mm=5,10 --shard 1/2 --save-runs 1 --out {dir}/out
    names: ["--save-runs", "1"]
    expect: "bifurc: --save-runs 1: needs the whole sweep, not a shard (run the sweep again without --shard to save runs)"
  # --- sequence files: PLUS .mha and 3D Slicer .seq.nrrd (bifurc detect; docs/file-formats.md) ---
  - id: plus-truncated
    area: PLUS sequence file
    case: pixel data shorter than DimSize (a truncated file)
    edit: [{file: "{dir}/s.mha", write: "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\nDimSize = 2 2 2\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nUltrasoundImageOrientation = MF\nSeq_Frame0000_ImageToProbeTransform = 0.2 0 0 -19 0 0.2 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_ProbeToReferenceTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_Timestamp = 0\nSeq_Frame0001_ImageToProbeTransform = 0.2 0 0 -19 0 0.2 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0001_ProbeToReferenceTransform = 1 0 0 0 0 1 0 1 0 0 1 0 0 0 0 1\nSeq_Frame0001_Timestamp = 1\nElementDataFile = LOCAL\nabcd"}]
    run: detect {dir}/s.mha --out {dir}/out
    names: ["{dir}/s.mha", ElementDataFile, DimSize]
    expect: "bifurc: {dir}/s.mha: ElementDataFile: 4 bytes of pixel data, DimSize 2 2 2 MET_UCHAR needs 8"
  - id: plus-header-lies
    area: PLUS sequence file
    case: a header that claims fewer frames than the data holds
    edit: [{file: "{dir}/s.mha", write: "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\nDimSize = 2 2 1\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nUltrasoundImageOrientation = MF\nSeq_Frame0000_ImageToProbeTransform = 0.2 0 0 -19 0 0.2 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_ProbeToReferenceTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_Timestamp = 0\nSeq_Frame0001_ImageToProbeTransform = 0.2 0 0 -19 0 0.2 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0001_ProbeToReferenceTransform = 1 0 0 0 0 1 0 1 0 0 1 0 0 0 0 1\nSeq_Frame0001_Timestamp = 1\nElementDataFile = LOCAL\nabcdefgh"}]
    run: detect {dir}/s.mha --out {dir}/out
    names: ["{dir}/s.mha", ElementDataFile, DimSize]
    expect: "bifurc: {dir}/s.mha: ElementDataFile: 8 bytes of pixel data, DimSize 2 2 1 MET_UCHAR needs 4"
  - id: plus-element-type
    area: PLUS sequence file
    case: float pixels (masks and B-mode are 8 or 16 bit)
    edit: [{file: "{dir}/s.mha", write: "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\nDimSize = 2 2 1\nElementSpacing = 1 1 1\nElementType = MET_FLOAT\nUltrasoundImageOrientation = MF\nSeq_Frame0000_ImageToProbeTransform = 0.2 0 0 -19 0 0.2 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_ProbeToReferenceTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_Timestamp = 0\nSeq_Frame0001_ImageToProbeTransform = 0.2 0 0 -19 0 0.2 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0001_ProbeToReferenceTransform = 1 0 0 0 0 1 0 1 0 0 1 0 0 0 0 1\nSeq_Frame0001_Timestamp = 1\nElementDataFile = LOCAL\nabcdefghijklmnop"}]
    run: detect {dir}/s.mha --out {dir}/out
    names: ["{dir}/s.mha", ElementType, MET_FLOAT]
    expect: "bifurc: {dir}/s.mha: ElementType: must be MET_UCHAR or MET_USHORT (got MET_FLOAT)"
  - id: plus-missing-transform
    area: PLUS sequence file
    case: no transform of the name --probe-to-world gives (default ProbeToReference)
    edit: [{file: "{dir}/s.mha", write: "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\nDimSize = 2 2 2\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nUltrasoundImageOrientation = MF\nSeq_Frame0000_ImageToProbeTransform = 0.2 0 0 -19 0 0.2 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_ProbeToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_Timestamp = 0\nSeq_Frame0001_ImageToProbeTransform = 0.2 0 0 -19 0 0.2 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0001_ProbeToTrackerTransform = 1 0 0 0 0 1 0 1 0 0 1 0 0 0 0 1\nSeq_Frame0001_Timestamp = 1\nElementDataFile = LOCAL\nabcdefgh"}]
    run: detect {dir}/s.mha --out {dir}/out
    names: ["{dir}/s.mha", Seq_Frame0000_ProbeToReferenceTransform]
    expect: "bifurc: {dir}/s.mha: Seq_Frame0000_ProbeToReferenceTransform: missing (the probe pose), and the frame's transforms (ImageToProbe, ProbeToTracker) do not connect Probe to Reference; choose another with --probe-to-world"
  # --- PLUS files as PLUS writes them, PLUS device sets and calibration (issue 44; docs/file-formats.md, docs/calibration.md) ---
  - id: plus-orientation-rf
    area: PLUS sequence file
    case: an RF orientation (FM) where 2D B-mode frames are read
    edit: [{file: "{dir}/s.mha", write: "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\nDimSize = 2 2 2\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nUltrasoundImageOrientation = FM\nSeq_Frame0000_ProbeToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_Timestamp = 0\nSeq_Frame0001_ProbeToTrackerTransform = 1 0 0 0 0 1 0 1 0 0 1 0 0 0 0 1\nSeq_Frame0001_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0001_Timestamp = 1\nElementDataFile = LOCAL\nabcdefgh"}]
    run: detect {dir}/s.mha --out {dir}/out
    names: ["{dir}/s.mha", UltrasoundImageOrientation, FM]
    expect: "bifurc: {dir}/s.mha: UltrasoundImageOrientation: must be MF, UF, MN or UN for 2D B-mode frames, optionally followed by A or D (the elevation axis, as PLUS writes MFA) (got FM)"
  - id: plus-probe-to-world-name
    area: PLUS sequence file
    case: --probe-to-world is not a PLUS transform name
    edit: [{file: "{dir}/s.mha", write: "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\nDimSize = 2 2 2\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nUltrasoundImageOrientation = MFA\nSeq_Frame0000_ProbeToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_Timestamp = 0\nSeq_Frame0001_ProbeToTrackerTransform = 1 0 0 0 0 1 0 1 0 0 1 0 0 0 0 1\nSeq_Frame0001_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0001_Timestamp = 1\nElementDataFile = LOCAL\nabcdefgh"}]
    run: detect {dir}/s.mha --probe-to-world probe --out {dir}/out
    names: [--probe-to-world, probe]
    expect: "bifurc: --probe-to-world probe: not a PLUS transform name FromToTo (frames starting with an upper-case letter, one 'To' between them, e.g. ProbeToReference)"
  - id: plus-no-calibration-for-detect
    area: PLUS sequence file
    case: a tracked recording without any calibration given to detect (ProbeToReference is composed; ImageToProbe cannot be)
    edit: [{file: "{dir}/s.mha", write: "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\nDimSize = 2 2 2\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nUltrasoundImageOrientation = MFA\nSeq_Frame0000_ProbeToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_Timestamp = 0\nSeq_Frame0001_ProbeToTrackerTransform = 1 0 0 0 0 1 0 1 0 0 1 0 0 0 0 1\nSeq_Frame0001_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0001_Timestamp = 1\nElementDataFile = LOCAL\nabcdefgh"}]
    run: detect {dir}/s.mha --out {dir}/out
    names: ["{dir}/s.mha", Seq_Frame0000_ImageToProbeTransform, --calibration]
    expect: "bifurc: {dir}/s.mha: Seq_Frame0000_ImageToProbeTransform: missing (the image-to-probe calibration), and the frame's transforms (ProbeToTracker, ReferenceToTracker) do not connect Image to Probe; name it with --image-to-probe or give --calibration calibration.yaml or a PLUS calibration (.xml)"
  - id: plus-skew-beyond-tolerance
    area: PLUS sequence file
    case: an affine ImageToProbe whose image axes meet at 88 deg (read as spacing x rotation up to 1 deg of skew)
    edit: [{file: "{dir}/s.mha", write: "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\nDimSize = 2 2 2\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nUltrasoundImageOrientation = MF\nSeq_Frame0000_ProbeToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_Timestamp = 0\nSeq_Frame0001_ProbeToTrackerTransform = 1 0 0 0 0 1 0 1 0 0 1 0 0 0 0 1\nSeq_Frame0001_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0001_Timestamp = 1\nSeq_Frame0000_ImageToProbeTransform = 0.099984769 0.0017452406 0 0 0.0017452406 0.099984769 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0001_ImageToProbeTransform = 0.099984769 0.0017452406 0 0 0.0017452406 0.099984769 0 0 0 0 1 0 0 0 0 1\nElementDataFile = LOCAL\nabcdefgh"}]
    run: detect {dir}/s.mha --probe-to-world ProbeToTracker --out {dir}/out
    names: ["{dir}/s.mha", Seq_Frame0000_ImageToProbeTransform, skew]
    expect: "bifurc: {dir}/s.mha: Seq_Frame0000_ImageToProbeTransform: image axes meet at 88 deg, a skew of 2 deg (at most 1 deg is read as spacing x rotation; PLUS warns beyond 1 deg too) (got 0.099984769 0.0017452406 0 0 0.0017452406 0.099984769 0 0 0 0 1 0 0 0 0 1)"
  - id: plus-element-spacing-one
    area: PLUS sequence file
    case: ElementSpacing 1 1 1 (PLUS's "spacing in the calibration") with a calibration.yaml that has no pixel_spacing_mm
    edit: [{file: "{dir}/s.mha", write: "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\nDimSize = 2 2 2\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nUltrasoundImageOrientation = MFA\nSeq_Frame0000_ProbeToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_Timestamp = 0\nSeq_Frame0001_ProbeToTrackerTransform = 1 0 0 0 0 1 0 1 0 0 1 0 0 0 0 1\nSeq_Frame0001_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0001_Timestamp = 1\nElementDataFile = LOCAL\nabcdefgh"}, {file: "{dir}/cal.yaml", write: "X_PI:\n  translation_mm: [1, 2, 3]\n  rotation_wxyz: [1, 0, 0, 0]\npose_time_offset_s: 0\n"}]
    run: detect {dir}/s.mha --probe-to-world ProbeToTracker --calibration {dir}/cal.yaml --out {dir}/out
    names: ["{dir}/s.mha", ElementSpacing, pixel_spacing_mm]
    expect: "bifurc: {dir}/s.mha: ElementSpacing: 1 1 1 is PLUS's 'spacing in the calibration', and the calibration file has no pixel_spacing_mm (write pixel_spacing_mm: [lateral, axial] in it, as bifurc calibrate does, or give the file's ImageToProbe, or a PLUS calibration .xml with --calibration)"
  - id: calibration-yaml-half-spacing
    area: calibration.yaml
    case: pixel_spacing_mm with one of its two values zero
    edit: [{file: "{dir}/s.mha", write: "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\nDimSize = 2 2 2\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nUltrasoundImageOrientation = MFA\nSeq_Frame0000_ProbeToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_Timestamp = 0\nSeq_Frame0001_ProbeToTrackerTransform = 1 0 0 0 0 1 0 1 0 0 1 0 0 0 0 1\nSeq_Frame0001_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0001_Timestamp = 1\nElementDataFile = LOCAL\nabcdefgh"}, {file: "{dir}/cal.yaml", write: "X_PI:\n  translation_mm: [1, 2, 3]\n  rotation_wxyz: [1, 0, 0, 0]\npose_time_offset_s: 0\npixel_spacing_mm: [0.1, 0]\n"}]
    run: detect {dir}/s.mha --probe-to-world ProbeToTracker --calibration {dir}/cal.yaml --out {dir}/out
    names: ["{dir}/cal.yaml", pixel_spacing_mm]
    expect: "bifurc: {dir}/cal.yaml: pixel_spacing_mm: both or neither must be given (got 0.1, 0)"
  - id: plus-calibration-xml-without-image-to-probe
    area: PLUS calibration (.xml)
    case: --calibration names a device set that holds no Image to Probe transform
    edit: [{file: "{dir}/s.mha", write: "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\nDimSize = 2 2 2\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nUltrasoundImageOrientation = MFA\nSeq_Frame0000_ProbeToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_Timestamp = 0\nSeq_Frame0001_ProbeToTrackerTransform = 1 0 0 0 0 1 0 1 0 0 1 0 0 0 0 1\nSeq_Frame0001_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0001_Timestamp = 1\nElementDataFile = LOCAL\nabcdefgh"}, {file: "{dir}/d.xml", write: "<PlusConfiguration><CoordinateDefinitions><Transform From=\"Phantom\" To=\"Reference\" Matrix=\"1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\"/></CoordinateDefinitions><PhantomDefinition><Geometry><Pattern Type=\"NWire\"><Wire Name=\"a\" EndPointFront=\"0 0 0\" EndPointBack=\"0 40 0\"/><Wire Name=\"m\" EndPointFront=\"5 0 0\" EndPointBack=\"25 40 0\"/><Wire Name=\"b\" EndPointFront=\"30 0 0\" EndPointBack=\"30 40 0\"/></Pattern></Geometry></PhantomDefinition></PlusConfiguration>"}]
    run: detect {dir}/s.mha --probe-to-world ProbeToTracker --calibration {dir}/d.xml --out {dir}/out
    names: ["{dir}/d.xml", CoordinateDefinitions, Image to Probe]
    expect: "bifurc: {dir}/d.xml: CoordinateDefinitions: no Image to Probe transform (the calibration; a device set holds one after PLUS's probe calibration)"
  - id: devset-not-xml
    area: PLUS device set
    case: --wires names a device set that is not well-formed XML
    edit: [{file: "{dir}/s.mha", write: "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\nDimSize = 2 2 2\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nUltrasoundImageOrientation = MFA\nSeq_Frame0000_ProbeToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_Timestamp = 0\nSeq_Frame0001_ProbeToTrackerTransform = 1 0 0 0 0 1 0 1 0 0 1 0 0 0 0 1\nSeq_Frame0001_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0001_Timestamp = 1\nElementDataFile = LOCAL\nabcdefgh"}, {file: "{dir}/d.xml", write: "<PlusConfiguration><Pattern></PlusConfiguration>"}]
    run: calibrate --sweep {dir}/s.mha --wires {dir}/d.xml --out {dir}/out
    names: ["{dir}/d.xml:1"]
    expect: "bifurc: {dir}/d.xml:1: not well-formed XML: mismatched tag"
  - id: devset-root
    area: PLUS device set
    case: --wires names an XML file that is not a device set (a calibration result)
    edit: [{file: "{dir}/s.mha", write: "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\nDimSize = 2 2 2\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nUltrasoundImageOrientation = MFA\nSeq_Frame0000_ProbeToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_Timestamp = 0\nSeq_Frame0001_ProbeToTrackerTransform = 1 0 0 0 0 1 0 1 0 0 1 0 0 0 0 1\nSeq_Frame0001_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0001_Timestamp = 1\nElementDataFile = LOCAL\nabcdefgh"}, {file: "{dir}/d.xml", write: "<ProbeCalibrationResult/>"}]
    run: calibrate --sweep {dir}/s.mha --wires {dir}/d.xml --out {dir}/out
    names: ["{dir}/d.xml", PlusConfiguration, ProbeCalibrationResult]
    expect: "bifurc: {dir}/d.xml:1: root element must be PlusConfiguration, a PLUS device set (got ProbeCalibrationResult)"
  - id: devset-doctype
    area: PLUS device set
    case: a DOCTYPE with entities (not read; no entity expansion)
    edit: [{file: "{dir}/s.mha", write: "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\nDimSize = 2 2 2\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nUltrasoundImageOrientation = MFA\nSeq_Frame0000_ProbeToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_Timestamp = 0\nSeq_Frame0001_ProbeToTrackerTransform = 1 0 0 0 0 1 0 1 0 0 1 0 0 0 0 1\nSeq_Frame0001_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0001_Timestamp = 1\nElementDataFile = LOCAL\nabcdefgh"}, {file: "{dir}/d.xml", write: "<!DOCTYPE x [<!ENTITY a \"aaaa\">]>\n<PlusConfiguration>&a;</PlusConfiguration>"}]
    run: calibrate --sweep {dir}/s.mha --wires {dir}/d.xml --out {dir}/out
    names: ["{dir}/d.xml:1", DOCTYPE]
    expect: "bifurc: {dir}/d.xml:1: not read: a DOCTYPE declaration (PLUS's files have none; entities are not read)"
  - id: devset-pattern-type
    area: PLUS device set
    case: a wire pattern other than NWire
    edit: [{file: "{dir}/s.mha", write: "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\nDimSize = 2 2 2\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nUltrasoundImageOrientation = MFA\nSeq_Frame0000_ProbeToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_Timestamp = 0\nSeq_Frame0001_ProbeToTrackerTransform = 1 0 0 0 0 1 0 1 0 0 1 0 0 0 0 1\nSeq_Frame0001_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0001_Timestamp = 1\nElementDataFile = LOCAL\nabcdefgh"}, {file: "{dir}/d.xml", write: "<PlusConfiguration><CoordinateDefinitions><Transform From=\"Phantom\" To=\"Reference\" Matrix=\"1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\"/></CoordinateDefinitions><PhantomDefinition><Geometry><Pattern Type=\"CIRS5\"><Wire Name=\"a\" EndPointFront=\"0 0 0\" EndPointBack=\"0 40 0\"/><Wire Name=\"m\" EndPointFront=\"5 0 0\" EndPointBack=\"25 40 0\"/><Wire Name=\"b\" EndPointFront=\"30 0 0\" EndPointBack=\"30 40 0\"/></Pattern></Geometry></PhantomDefinition></PlusConfiguration>"}]
    run: calibrate --sweep {dir}/s.mha --wires {dir}/d.xml --out {dir}/out
    names: ["{dir}/d.xml:1", Pattern Type, CIRS5]
    expect: "bifurc: {dir}/d.xml:1: Pattern Type: must be NWire, the only pattern a freehand calibration reads (got CIRS5)"
  - id: devset-no-registration
    area: PLUS device set
    case: a phantom definition without the Phantom to Reference registration
    edit: [{file: "{dir}/s.mha", write: "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\nDimSize = 2 2 2\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nUltrasoundImageOrientation = MFA\nSeq_Frame0000_ProbeToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_Timestamp = 0\nSeq_Frame0001_ProbeToTrackerTransform = 1 0 0 0 0 1 0 1 0 0 1 0 0 0 0 1\nSeq_Frame0001_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0001_Timestamp = 1\nElementDataFile = LOCAL\nabcdefgh"}, {file: "{dir}/d.xml", write: "<PlusConfiguration><CoordinateDefinitions></CoordinateDefinitions><PhantomDefinition><Geometry><Pattern Type=\"NWire\"><Wire Name=\"a\" EndPointFront=\"0 0 0\" EndPointBack=\"0 40 0\"/><Wire Name=\"m\" EndPointFront=\"5 0 0\" EndPointBack=\"25 40 0\"/><Wire Name=\"b\" EndPointFront=\"30 0 0\" EndPointBack=\"30 40 0\"/></Pattern></Geometry></PhantomDefinition></PlusConfiguration>"}]
    run: calibrate --sweep {dir}/s.mha --wires {dir}/d.xml --out {dir}/out
    names: ["{dir}/d.xml", Phantom to Reference]
    expect: "bifurc: {dir}/d.xml: CoordinateDefinitions: no Phantom to Reference transform (the phantom registration the wires need)"
  - id: devset-sides-not-parallel
    area: PLUS device set
    case: an N-wire whose side wires are not parallel
    edit: [{file: "{dir}/s.mha", write: "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\nDimSize = 2 2 2\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nUltrasoundImageOrientation = MFA\nSeq_Frame0000_ProbeToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_Timestamp = 0\nSeq_Frame0001_ProbeToTrackerTransform = 1 0 0 0 0 1 0 1 0 0 1 0 0 0 0 1\nSeq_Frame0001_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0001_Timestamp = 1\nElementDataFile = LOCAL\nabcdefgh"}, {file: "{dir}/d.xml", write: "<PlusConfiguration><CoordinateDefinitions><Transform From=\"Phantom\" To=\"Reference\" Matrix=\"1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\"/></CoordinateDefinitions><PhantomDefinition><Geometry><Pattern Type=\"NWire\"><Wire Name=\"a\" EndPointFront=\"0 0 0\" EndPointBack=\"0 40 0\"/><Wire Name=\"m\" EndPointFront=\"5 0 0\" EndPointBack=\"25 40 0\"/><Wire Name=\"b\" EndPointFront=\"30 0 0\" EndPointBack=\"35 40 0\"/></Pattern></Geometry></PhantomDefinition></PlusConfiguration>"}]
    run: calibrate --sweep {dir}/s.mha --wires {dir}/d.xml --out {dir}/out
    names: ["{dir}/d.xml:1", PhantomDefinition, "7.13 deg"]
    expect: "bifurc: {dir}/d.xml:1: PhantomDefinition: n_wires[0] (a, m, b): side wires must be parallel (they are 7.13 deg apart)"
  - id: devset-no-phantom
    area: PLUS device set
    case: --wires names a device set without a PhantomDefinition
    edit: [{file: "{dir}/s.mha", write: "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\nDimSize = 2 2 2\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nUltrasoundImageOrientation = MFA\nSeq_Frame0000_ProbeToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_Timestamp = 0\nSeq_Frame0001_ProbeToTrackerTransform = 1 0 0 0 0 1 0 1 0 0 1 0 0 0 0 1\nSeq_Frame0001_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0001_Timestamp = 1\nElementDataFile = LOCAL\nabcdefgh"}, {file: "{dir}/d.xml", write: "<PlusConfiguration/>"}]
    run: calibrate --sweep {dir}/s.mha --wires {dir}/d.xml --out {dir}/out
    names: ["{dir}/d.xml", PhantomDefinition]
    expect: "bifurc: {dir}/d.xml: PhantomDefinition: missing (--wires needs the calibration phantom's wires)"
  - id: calibrate-probe-frame
    area: bifurc calibrate
    case: the probe pose named in another frame than the device set's wires
    edit: [{file: "{dir}/s.mha", write: "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\nDimSize = 2 2 2\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nUltrasoundImageOrientation = MFA\nSeq_Frame0000_ProbeToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_Timestamp = 0\nSeq_Frame0001_ProbeToTrackerTransform = 1 0 0 0 0 1 0 1 0 0 1 0 0 0 0 1\nSeq_Frame0001_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0001_Timestamp = 1\nElementDataFile = LOCAL\nabcdefgh"}, {file: "{dir}/d.xml", write: "<PlusConfiguration><CoordinateDefinitions><Transform From=\"Phantom\" To=\"Reference\" Matrix=\"1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\"/></CoordinateDefinitions><PhantomDefinition><Geometry><Pattern Type=\"NWire\"><Wire Name=\"a\" EndPointFront=\"0 0 0\" EndPointBack=\"0 40 0\"/><Wire Name=\"m\" EndPointFront=\"5 0 0\" EndPointBack=\"25 40 0\"/><Wire Name=\"b\" EndPointFront=\"30 0 0\" EndPointBack=\"30 40 0\"/></Pattern></Geometry></PhantomDefinition></PlusConfiguration>"}]
    run: calibrate --sweep {dir}/s.mha --wires {dir}/d.xml --probe-to-world ProbeToTracker --out {dir}/out
    names: [--probe-to-world, ProbeToTracker, Reference]
    expect: "bifurc: --probe-to-world ProbeToTracker: the device set's wires are in Reference (Phantom to Reference); name the probe pose in it, e.g. ProbeToReference"
  - id: calibrate-no-spacing
    area: bifurc calibrate
    case: a PLUS recording without calibration, ElementSpacing 1 1 1, and no nominal spacing anywhere
    edit: [{file: "{dir}/s.mha", write: "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\nDimSize = 2 2 2\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nUltrasoundImageOrientation = MFA\nSeq_Frame0000_ProbeToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_Timestamp = 0\nSeq_Frame0001_ProbeToTrackerTransform = 1 0 0 0 0 1 0 1 0 0 1 0 0 0 0 1\nSeq_Frame0001_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0001_Timestamp = 1\nElementDataFile = LOCAL\nabcdefgh"}, {file: "{dir}/d.xml", write: "<PlusConfiguration><CoordinateDefinitions><Transform From=\"Phantom\" To=\"Reference\" Matrix=\"1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\"/></CoordinateDefinitions><PhantomDefinition><Geometry><Pattern Type=\"NWire\"><Wire Name=\"a\" EndPointFront=\"0 0 0\" EndPointBack=\"0 40 0\"/><Wire Name=\"m\" EndPointFront=\"5 0 0\" EndPointBack=\"25 40 0\"/><Wire Name=\"b\" EndPointFront=\"30 0 0\" EndPointBack=\"30 40 0\"/></Pattern></Geometry></PhantomDefinition></PlusConfiguration>"}]
    run: calibrate --sweep {dir}/s.mha --wires {dir}/d.xml --out {dir}/out
    names: ["{dir}/s.mha", ElementSpacing, nominal_pixel_spacing_mm]
    expect: "bifurc: {dir}/s.mha: ElementSpacing: 1 1 1 is PLUS's 'spacing in the calibration', and there is no ImageToProbeTransform (give a device set with a nominal spacing to --wires, or --set calibration.estimator.nominal_pixel_spacing_mm=[LATERAL,AXIAL])"
  - id: calibrate-no-prior-no-n-wires
    area: bifurc calibrate
    case: a recording without calibration and a wires file without N-wire patterns (nothing to start from)
    edit: [{file: "{dir}/s.mha", write: "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\nDimSize = 2 2 2\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nUltrasoundImageOrientation = MFA\nSeq_Frame0000_ProbeToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_Timestamp = 0\nSeq_Frame0001_ProbeToTrackerTransform = 1 0 0 0 0 1 0 1 0 0 1 0 0 0 0 1\nSeq_Frame0001_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0001_Timestamp = 1\nElementDataFile = LOCAL\nabcdefgh"}, {file: "{dir}/w.yaml", write: "X_WT:\n  translation_mm: [0, 0, 0]\n  rotation_wxyz: [1, 0, 0, 0]\nwires:\n  - {name: a, from_mm: [0, 0, 0], to_mm: [0, 40, 0]}\n  - {name: b, from_mm: [30, 0, 0], to_mm: [30, 40, 0]}\n"}]
    run: calibrate --sweep {dir}/s.mha --wires {dir}/w.yaml --set calibration.estimator.nominal_pixel_spacing_mm=[0.1,0.1] --out {dir}/out
    names: ["{dir}/s.mha", N-wire, n_wires]
    expect: "bifurc: {dir}/s.mha: the sweep has no calibration: a calibration without a prior needs N-wire patterns in the wires file (n_wires, or a PLUS device set's PhantomDefinition)"
  - id: calibrate-validation-without-n-wires
    area: bifurc calibrate
    case: --validation with a wires file without N-wire patterns (PLUS's errors are N-wire errors)
    edit: [{file: "{dir}/s.mha", write: "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\nDimSize = 2 2 2\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nUltrasoundImageOrientation = MFA\nSeq_Frame0000_ProbeToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_Timestamp = 0\nSeq_Frame0001_ProbeToTrackerTransform = 1 0 0 0 0 1 0 1 0 0 1 0 0 0 0 1\nSeq_Frame0001_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0001_Timestamp = 1\nElementDataFile = LOCAL\nabcdefgh"}, {file: "{dir}/w.yaml", write: "X_WT:\n  translation_mm: [0, 0, 0]\n  rotation_wxyz: [1, 0, 0, 0]\nwires:\n  - {name: a, from_mm: [0, 0, 0], to_mm: [0, 40, 0]}\n  - {name: b, from_mm: [30, 0, 0], to_mm: [30, 40, 0]}\n"}]
    run: calibrate --sweep {dir}/s.mha --wires {dir}/w.yaml --validation {dir}/s.mha --out {dir}/out
    names: [--validation, "{dir}/s.mha", N-wires]
    expect: "bifurc: --validation {dir}/s.mha: PLUS's validation errors need N-wires (n_wires in the wires file {dir}/w.yaml, or a PLUS device set)"
  - id: wires-n-wire-unknown-name
    area: wires file
    case: an N-wire pattern naming a wire that is not listed
    edit: [{file: "{dir}/s.mha", write: "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\nDimSize = 2 2 2\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nUltrasoundImageOrientation = MFA\nSeq_Frame0000_ProbeToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0000_Timestamp = 0\nSeq_Frame0001_ProbeToTrackerTransform = 1 0 0 0 0 1 0 1 0 0 1 0 0 0 0 1\nSeq_Frame0001_ReferenceToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nSeq_Frame0001_Timestamp = 1\nElementDataFile = LOCAL\nabcdefgh"}, {file: "{dir}/w.yaml", write: "X_WT:\n  translation_mm: [0, 0, 0]\n  rotation_wxyz: [1, 0, 0, 0]\nwires:\n  - {name: a, from_mm: [0, 0, 0], to_mm: [0, 40, 0]}\n  - {name: b, from_mm: [30, 0, 0], to_mm: [30, 40, 0]}\nn_wires:\n  - {side_a: a, diagonal: m, side_b: b}\n"}]
    run: calibrate --sweep {dir}/s.mha --wires {dir}/w.yaml --out {dir}/out
    names: ["{dir}/w.yaml:8:27", n_wires, diagonal]
    expect: "bifurc: {dir}/w.yaml:8:27: n_wires[0].diagonal: must name a wire of the wires list (got m)"
  - id: freehand-parallel-wires
    area: bifurc calibrate (freehand)
    case: a simulated freehand recording of a phantom with parallel wires (a PLUS phantom definition holds N-wires only)
    run: "calibrate {src}/scenarios/calibration_freehand.yaml --set 'calibration.phantom.parallel_wires=[{x_mm: 14, depth_mm: 44}]' --out {dir}/out"
    names: [calibration.phantom.parallel_wires]
    expect: "bifurc: calibration.phantom.parallel_wires: a PLUS phantom definition holds N-wires only (set parallel_wires: [] for calibration.acquisition: freehand)"
  - id: seq-nrrd-type
    area: Slicer .seq.nrrd
    case: float pixels
    edit: [{file: "{dir}/s.seq.nrrd", write: "NRRD0004\ntype: float\ndimension: 4\nsizes: 1 1 1 2\nencoding: raw\nendian: little\n\nabcdefgh"}]
    run: detect {dir}/s.seq.nrrd --out {dir}/out
    names: ["{dir}/s.seq.nrrd", type, float]
    expect: "bifurc: {dir}/s.seq.nrrd: type: must be uint8 or uint16 (got float)"

  # --- settings that contradict each other: a mode whose evidence another key turns off ---
  - id: typing-doppler-without-doppler
    area: scenario (cross-key)
    case: Doppler vessel typing with colour Doppler off (its default)
    run: run {src}/scenarios/pig.yaml --set pipeline.vessel_typing=doppler --out {dir}/out
    names: [pipeline.vessel_typing, ultrasound.doppler.enabled]
    expect: "bifurc: pipeline.vessel_typing: doppler reads each track's colour Doppler flow, which ultrasound.doppler.enabled: false does not simulate; set ultrasound.doppler.enabled: true (or pipeline.vessel_typing: none)"
  - id: typing-both-realism-off
    area: scenario (cross-key)
    case: typing by Doppler and compression with the realism (and so the veins' compression) off
    run: run {src}/scenarios/default.yaml --set pipeline.vessel_typing=both --set ultrasound.doppler.enabled=true --set ultrasound.realism.enabled=false --out {dir}/out
    names: [pipeline.vessel_typing, ultrasound.realism.enabled]
    expect: "bifurc: pipeline.vessel_typing: both reads veins flattening under the probe, which ultrasound.realism.enabled: false does not simulate; set ultrasound.realism.enabled: true (or pipeline.vessel_typing: none)"
  - id: typing-compression-constant-force
    area: scenario (cross-key)
    case: compression typing on a straight sweep whose force does not change (force_modulation_n 0, its default)
    run: run {src}/scenarios/default.yaml --set pipeline.vessel_typing=compression --out {dir}/out
    names: [pipeline.vessel_typing, ultrasound.realism.compression.force_modulation_n]
    expect: "bifurc: pipeline.vessel_typing: compression reads the probe force as it changes, which a straight sweep with ultrasound.realism.compression.force_modulation_n: 0 neither changes nor records; set it to at least pipeline.typing_min_force_swing_n (2 N), or use scan.poses: robot with scan.press_depth_mm"
  - id: save-doppler-without-doppler
    area: bifurc run --save
    case: "--save doppler with colour Doppler off"
    run: run {src}/scenarios/default.yaml --save doppler --out {dir}/out
    names: ["--save doppler", ultrasound.doppler.enabled]
    expect: "bifurc: --save doppler: writes the colour Doppler frames, which ultrasound.doppler.enabled: false does not simulate; set ultrasound.doppler.enabled: true"
  - id: save-needle-without-needle
    area: bifurc run --save
    case: "--save needle with the needle off"
    run: run {src}/scenarios/default.yaml --set needle.enabled=false --save needle --out {dir}/out
    names: ["--save needle", needle.enabled]
    expect: "bifurc: --save needle: writes the needle's frames, which needle.enabled: false does not send; set needle.enabled: true"
  - id: detect-doppler-typing-without-doppler-frames
    area: recorded sweep (cross-key)
    case: Doppler vessel typing on a recorded sweep without a doppler column
    sweep: true
    run: detect {dir}/sweep --set pipeline.vessel_typing=doppler --out {dir}/out
    names: [pipeline.vessel_typing, "{dir}/sweep", doppler]
    expect: "bifurc: pipeline.vessel_typing: doppler reads colour Doppler frames, which {dir}/sweep has none of (no doppler column in frames.csv); record them (bifurc run --save doppler with ultrasound.doppler.enabled: true) or set pipeline.vessel_typing: none"
  - id: detect-compression-typing-without-force
    area: recorded sweep (cross-key)
    case: compression vessel typing on a recorded sweep without a force_n column
    sweep: true
    run: detect {dir}/sweep --set pipeline.vessel_typing=compression --out {dir}/out
    names: [pipeline.vessel_typing, "{dir}/sweep", force_n]
    expect: "bifurc: pipeline.vessel_typing: compression reads the probe force of each frame, which {dir}/sweep has none of (no force_n column in frames.csv); record it or set pipeline.vessel_typing: none"
  - id: detect-oracle-typing
    area: recorded sweep (cross-key)
    case: oracle vessel typing (the exact labels) on a recorded sweep
    sweep: true
    run: detect {dir}/sweep --set pipeline.vessel_typing=oracle --out {dir}/out
    names: [pipeline.vessel_typing, oracle, "{dir}/sweep"]
    expect: "bifurc: pipeline.vessel_typing: oracle types tracks by the exact labels, which a recorded sweep ({dir}/sweep) does not have; use doppler, compression or both, or none"
  # --- segmentations from outside (segmentation.backend: command | python; docs/your-method.md) ---
  - id: segmentation-command-empty
    area: segmentation command
    case: the command backend without a command
    run: run scenarios/default.yaml --set segmentation.backend=command --out {dir}/out
    names: [segmentation.command, empty]
    expect: "bifurc: segmentation.command: empty: give the command as a list of arguments, e.g. [my_program, $IN, $OUT] (placeholders $IN, $OUT, $SPACING_X_MM, $SPACING_Y_MM)"
  - id: segmentation-command-unknown-placeholder
    area: segmentation command
    case: a placeholder the harness does not know
    run: run scenarios/default.yaml --set segmentation.backend=command --set 'segmentation.command=[seg.py, $INPUT, $OUT]' --out {dir}/out
    names: [segmentation.command, $INPUT]
    expect: "bifurc: segmentation.command: unknown placeholder $INPUT in [seg.py $INPUT $OUT] (known: $IN, $OUT, $SPACING_X_MM, $SPACING_Y_MM; $$ is a literal $)"
  - id: segmentation-command-no-out
    area: segmentation command
    case: a command that does not name the output folder
    run: run scenarios/default.yaml --set segmentation.backend=command --set 'segmentation.command=[/bin/true, $IN]' --out {dir}/out
    names: [segmentation.command, $OUT]
    expect: "bifurc: segmentation.command: [/bin/true $IN] does not name $OUT (the harness's folders are made for each run: the command must take them as arguments)"
  - id: segmentation-command-not-found
    area: segmentation command
    case: a program that is not on PATH
    run: run scenarios/default.yaml --set segmentation.backend=command --set 'segmentation.command=[no-such-segmenter, $IN, $OUT]' --out {dir}/out
    names: [segmentation.command, no-such-segmenter]
    expect: "bifurc: segmentation.command: [no-such-segmenter $IN $OUT]: cannot run no-such-segmenter: no executable of that name on PATH"
  - id: segmentation-command-exit-status
    area: segmentation command
    case: the command exits with status 3 (the tail of its stderr is shown)
    edit: [{file: "{dir}/s.yaml", write: "scan: {length_mm: 4}\nprobe: {num_scanlines: 64, samples_per_line: 128, image_width_px: 64, image_height_px: 64}\nsegmentation: {backend: command, command: ['/bin/sh', '-c', 'echo loading the model >&2; echo model weights missing >&2; exit 3', '$IN', '$OUT']}\n"}]
    run: run {dir}/s.yaml --out {dir}/out --quiet
    names: [segmentation.command, "status 3", "model weights missing"]
    expect: "bifurc: segmentation.command: [/bin/sh -c \"echo loading the model >&2; echo model weights missing >&2; exit 3\" $IN $OUT] exited with status 3 (stderr ends: loading the model | model weights missing)"
  - id: segmentation-command-timeout
    area: segmentation command
    case: the command outlives segmentation.command_timeout_s (killed with its process group)
    edit: [{file: "{dir}/s.yaml", write: "scan: {length_mm: 4}\nprobe: {num_scanlines: 64, samples_per_line: 128, image_width_px: 64, image_height_px: 64}\nsegmentation: {backend: command, command_timeout_s: 0.5, command: ['/bin/sh', '-c', 'sleep 60 & sleep 60', '$IN', '$OUT']}\n"}]
    run: run {dir}/s.yaml --out {dir}/out --quiet
    names: [segmentation.command, segmentation.command_timeout_s, "0.5 s"]
    expect: "bifurc: segmentation.command: [/bin/sh -c \"sleep 60 & sleep 60\" $IN $OUT] outlived its timeout of 0.5 s (segmentation.command_timeout_s) and was killed with its process group (nothing on stderr)"
  - id: segmentation-command-masks-missing
    area: segmentation command
    case: the command writes no masks
    edit: [{file: "{dir}/s.yaml", write: "scan: {length_mm: 4}\nprobe: {num_scanlines: 64, samples_per_line: 128, image_width_px: 64, image_height_px: 64}\nsegmentation: {backend: command, command: ['/bin/sh', '-c', 'true', '$IN', '$OUT']}\n"}]
    run: run {dir}/s.yaml --out {dir}/out --quiet
    names: [segmentation.command, $OUT/00000.png, missing]
    expect: "bifurc: segmentation.command: $OUT/00000.png: file missing (the command wrote 0 of the 3 masks of the png layout)"
  - id: segmentation-command-mask-size
    area: segmentation command
    case: masks of another size than the frames
    edit:
      - {file: "{dir}/small.png", image: {width: 8, height: 8, type: 8UC1}}
      - {file: "{dir}/s.yaml", write: "scan: {length_mm: 4}\nprobe: {num_scanlines: 64, samples_per_line: 128, image_width_px: 64, image_height_px: 64}\nsegmentation: {backend: command, command: ['/bin/sh', '-c', 'for f in \"$$0\"/*.png; do cp {dir}/small.png \"$$1/$$(basename $$f)\"; done', '$IN', '$OUT']}\n"}
    run: run {dir}/s.yaml --out {dir}/out --quiet
    names: [segmentation.command, $OUT/00000.png, 64x64, 8x8]
    expect: "bifurc: segmentation.command: $OUT/00000.png: must be 64x64 like its frame (got 8x8)"
  - id: segmentation-command-mask-type
    area: segmentation command
    case: colour masks (3 channels)
    edit:
      - {file: "{dir}/colour.png", image: {width: 64, height: 64, type: 8UC3}}
      - {file: "{dir}/s.yaml", write: "scan: {length_mm: 4}\nprobe: {num_scanlines: 64, samples_per_line: 128, image_width_px: 64, image_height_px: 64}\nsegmentation: {backend: command, command: ['/bin/sh', '-c', 'for f in \"$$0\"/*.png; do cp {dir}/colour.png \"$$1/$$(basename $$f)\"; done', '$IN', '$OUT']}\n"}
    run: run {dir}/s.yaml --out {dir}/out --quiet
    names: [segmentation.command, $OUT/00000.png, 3 channels]
    expect: "bifurc: segmentation.command: $OUT/00000.png: must be a single-channel 8- or 16-bit image, non-zero = vessel (got 3 channels of 8-bit)"
  - id: segmentation-command-mask-count
    area: segmentation command
    case: a sequence of one mask for a sweep of three frames (slicer layout)
    edit:
      - {file: "{dir}/one.nrrd", write: "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 64 64 1\nencoding: raw\n\n"}
      - {file: "{dir}/w.sh", write: "cp {dir}/one.nrrd \"$2\"/m.nrrd\nhead -c 4096 /dev/zero >> \"$2\"/m.nrrd\n"}
      - {file: "{dir}/s.yaml", write: "scan: {length_mm: 4}\nprobe: {num_scanlines: 64, samples_per_line: 128, image_width_px: 64, image_height_px: 64}\nsegmentation: {backend: command, command_layout: slicer, command: ['/bin/sh', '{dir}/w.sh', '$IN', '$OUT']}\n"}
    run: run {dir}/s.yaml --out {dir}/out --quiet
    names: [segmentation.command, 1 mask, 3 frames]
    expect: "bifurc: segmentation.command [/bin/sh {dir}/w.sh $IN $OUT] returned 1 mask for 3 frames (one mask per frame, in frame order)"
  - id: segmentation-python-on-the-command-line
    area: segmentation command
    case: the python backend outside the Python module
    run: run scenarios/default.yaml --set segmentation.backend=python --out {dir}/out
    names: [segmentation.backend, python]
    expect: "bifurc: segmentation.backend: python segments with a Python function: bifurc.run(..., segmenter=fn) or bifurc.suite(..., segmenter=fn); on the command line use segmentation.backend: command"
  # --- methods from outside (method.backend: command | python; predictions.json; docs/your-method.md) ---
  - id: method-command-empty
    area: method command
    case: the command method without a command
    sweep: true
    run: detect {dir}/sweep --set method.backend=command --out {dir}/out
    names: [method.command, empty]
    expect: "bifurc: method.command: empty: give the command as a list of arguments, e.g. [my_program, $IN, $OUT] (placeholders $IN, $OUT)"
  - id: method-command-exit-status
    area: method command
    case: the method exits with status 4 (the tail of its stderr is shown)
    sweep: true
    run: detect {dir}/sweep --set method.backend=command --set 'method.command=[/bin/sh, -c, "echo cannot find the model >&2; exit 4", $IN, $OUT]' --out {dir}/out
    names: [method.command, "status 4", "cannot find the model"]
    expect: "bifurc: method.command: [/bin/sh -c \"echo cannot find the model >&2; exit 4\" $IN $OUT] exited with status 4 (stderr ends: cannot find the model)"
  - id: method-command-timeout
    area: method command
    case: the method outlives method.command_timeout_s (killed with its process group)
    sweep: true
    run: detect {dir}/sweep --set method.backend=command --set method.command_timeout_s=0.5 --set 'method.command=[/bin/sh, -c, "sleep 60", $IN, $OUT]' --out {dir}/out
    names: [method.command, method.command_timeout_s]
    expect: "bifurc: method.command: [/bin/sh -c \"sleep 60\" $IN $OUT] outlived its timeout of 0.5 s (method.command_timeout_s) and was killed with its process group (nothing on stderr)"
  - id: method-no-predictions
    area: method command
    case: the method writes no predictions.json
    sweep: true
    run: detect {dir}/sweep --set method.backend=command --set 'method.command=[/bin/sh, -c, true, $IN, $OUT]' --out {dir}/out
    names: [method.command, $OUT/predictions.json]
    expect: "bifurc: method.command: [/bin/sh -c true $IN $OUT] wrote no predictions.json ($OUT/predictions.json: file missing)"
  - id: method-predictions-malformed
    area: predictions.json
    case: malformed JSON (cut short)
    sweep: true
    edit: [{file: "{dir}/p.json", write: "{\"bifurcations\": ["}]
    run: detect {dir}/sweep --set method.backend=command --set 'method.command=[/bin/sh, -c, "cp {dir}/p.json $$1/predictions.json", $IN, $OUT]' --out {dir}/out
    names: [method.command, $OUT/predictions.json, invalid JSON]
    expect: "bifurc: method.command: $OUT/predictions.json: invalid JSON: [json.exception.parse_error.101] parse error at line 1, column 19: syntax error while parsing value - unexpected end of input; expected '[', '{', or a literal"
  - id: method-predictions-nan
    area: predictions.json
    case: a NaN position (NaN is no JSON number)
    sweep: true
    edit: [{file: "{dir}/p.json", write: "{\"bifurcations\": [{\"position_mm\": [1, NaN, 3]}]}"}]
    run: detect {dir}/sweep --set method.backend=command --set 'method.command=[/bin/sh, -c, "cp {dir}/p.json $$1/predictions.json", $IN, $OUT]' --out {dir}/out
    names: [method.command, $OUT/predictions.json, NaN]
    expect: "bifurc: method.command: $OUT/predictions.json: bifurcations[0].position_mm[1]: NaN is not a JSON number (write finite numbers; Python: json.dump(..., allow_nan=False) finds them)"
  - id: method-predictions-out-of-scene
    area: predictions.json
    case: a position 100 m away (metres taken for millimetres, or another frame)
    sweep: true
    edit: [{file: "{dir}/p.json", write: "{\"bifurcations\": [{\"position_mm\": [100000, 2, 3]}]}"}]
    run: detect {dir}/sweep --set method.backend=command --set 'method.command=[/bin/sh, -c, "cp {dir}/p.json $$1/predictions.json", $IN, $OUT]' --out {dir}/out
    names: [$OUT/predictions.json, "bifurcations[0].position_mm", outside the scene]
    expect: "bifurc: method.command: $OUT/predictions.json: bifurcations[0].position_mm: lies outside the scene: more than 50 mm outside the box of the sweep's image planes (-18.93..18.93, 0..8.333, -49.8..0 mm in W; got [100000, 2, 3]): positions are millimetres in the frame of frames.csv's poses"
  - id: method-predictions-unknown-field
    area: predictions.json
    case: an unknown field (insertion_point for insertion_point_mm)
    sweep: true
    edit: [{file: "{dir}/p.json", write: "{\"bifurcations\": [], \"insertion_point\": [1, 2, 3]}"}]
    run: detect {dir}/sweep --set method.backend=command --set 'method.command=[/bin/sh, -c, "cp {dir}/p.json $$1/predictions.json", $IN, $OUT]' --out {dir}/out
    names: [$OUT/predictions.json, insertion_point, unknown field]
    expect: "bifurc: method.command: $OUT/predictions.json: insertion_point: unknown field (predictions.json has bifurcations, insertion_point_mm, method, vessel_centres)"
  - id: method-python-on-the-command-line
    area: method command
    case: the python method outside the Python module
    run: run scenarios/default.yaml --set method.backend=python --out {dir}/out
    names: [method.backend, python]
    expect: "bifurc: method.backend: python runs a Python function: bifurc.run(..., method=fn) or bifurc.suite(..., method=fn); on the command line use method.backend: command"
  - id: method-command-with-vessel-typing
    area: scenario (cross-key)
    case: BIFURC's vessel typing with a method from outside
    run: run scenarios/default.yaml --set ultrasound.doppler.enabled=true --set pipeline.vessel_typing=doppler --set method.backend=command --set 'method.command=[tools/examples/split_baseline.py, $IN, $OUT]' --out {dir}/out
    names: [pipeline.vessel_typing, method.backend, none]
    expect: "bifurc: pipeline.vessel_typing: doppler types BIFURC's tracks, which method.backend: command does not make; set pipeline.vessel_typing: none (or method.backend: bifurc)"
  # --- bifurc score ---
  - id: score-predictions-unknown-field
    area: bifurc score
    case: predictions with an unknown field of a bifurcation
    sweep: true
    edit: [{file: "{dir}/p.json", write: "{\"bifurcations\": [{\"position_mm\": [1, 2, 3], \"score\": 0.9}]}"}]
    run: score {dir}/p.json --truth {dir}/sweep/ground_truth.json --out {dir}/out
    names: ["{dir}/p.json", "bifurcations[0].score", unknown field]
    expect: "bifurc: {dir}/p.json: bifurcations[0].score: unknown field (bifurcations[0] has confidence, position_mm, time_s)"
  - id: score-predictions-without-bifurcations
    area: bifurc score
    case: predictions without their bifurcations list
    sweep: true
    edit: [{file: "{dir}/p.json", write: "{\"insertion_point_mm\": [1, 2, 3]}"}]
    run: score {dir}/p.json --truth {dir}/sweep/ground_truth.json --out {dir}/out
    names: ["{dir}/p.json", bifurcations]
    expect: "bifurc: {dir}/p.json: bifurcations: missing or not a list (expected [{position_mm, time_s, confidence}, ...], [] for none)"
  - id: score-predictions-out-of-the-sweeps-scene
    area: bifurc score
    case: a position outside the scene of the sweep given with --sweep
    sweep: true
    edit: [{file: "{dir}/p.json", write: "{\"bifurcations\": [{\"position_mm\": [1, 2, 300]}]}"}]
    run: score {dir}/p.json --truth {dir}/sweep/ground_truth.json --sweep {dir}/sweep --out {dir}/out
    names: ["{dir}/p.json", "bifurcations[0].position_mm", outside the scene]
    expect: "bifurc: {dir}/p.json: bifurcations[0].position_mm: lies outside the scene: more than 50 mm outside the box of the sweep's image planes (-18.93..18.93, 0..8.333, -49.8..0 mm in W; got [1, 2, 300]): positions are millimetres in the frame of frames.csv's poses"
