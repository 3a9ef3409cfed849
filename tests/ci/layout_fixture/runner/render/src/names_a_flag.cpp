// A fixture of tests/ci (ci/layout_detects_a_flag): a library below the CLI naming a flag, which
// check_layout.py must refuse. Not compiled.
const char* kMessage = "--pass Cube A: six images";
