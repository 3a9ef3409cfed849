# golden tests (owned by the golden work).
