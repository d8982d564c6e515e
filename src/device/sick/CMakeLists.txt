# The SICK driver: the CoLa-B conversation over TCP (POSIX sockets) and the Device; the framing and
# the LMDscandata decoder are io's (src/io/sensors/), shared with the capture reader.
helix_library(sick
  SOURCES
    cola_client.cpp
    sick_spec.cpp
    sick_device.cpp
  PUBLIC_DEPS helix_device helix_hsif helix_io helix_core Threads::Threads
)
