# viewer tests (owned by the viewer work).
