# GL and golden tests are registered here (labels: gl, golden).
