# bench tests (owned by the bench work).
