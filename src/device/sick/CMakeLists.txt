# The SICK driver: CoLa-B over TCP (POSIX sockets), the LMDscandata telegram decoder, the Device.
helix_library(sick
  SOURCES
    cola_frame.cpp
    cola_client.cpp
    scan_telegram.cpp
    sick_spec.cpp
    sick_device.cpp
  PUBLIC_DEPS helix_device helix_hsif helix_core Threads::Threads
)
