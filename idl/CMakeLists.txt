# idl: wire types (swarm.idl via idlc_generate) and the RAII layer over the Cyclone C API.
# Owned by the DDS runtime work; until it lands this is an empty interface target.
add_library(bnl_wire INTERFACE)
