# idlc-generated wire types (see idl/*.idl)
