extern "C" int toyrun_oiio_placeholder() { return 0; }
