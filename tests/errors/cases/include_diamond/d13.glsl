// the leaf
