# idl: wire types (swarm.idl via idlc_generate) and the RAII layer over the Cyclone C API
# (participant, topic, reader, writer, waitset, QoS profiles), the per-run Cyclone config, the
# domain-id claim and core <-> wire conversion. Only this folder and *_node.* files see dds/dds.h.
idlc_generate(TARGET swarm_idl_types FILES ${CMAKE_CURRENT_SOURCE_DIR}/swarm.idl)
add_subdirectory(files)

file(GLOB wire_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(bnl_wire STATIC ${wire_sources} ${CMAKE_CURRENT_BINARY_DIR}/swarm.c)
add_dependencies(bnl_wire swarm_idl_types_generate)
target_include_directories(bnl_wire PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(bnl_wire PUBLIC CycloneDDS::ddsc bnl_core_formation bnl_run_files
  PRIVATE spdlog::spdlog bnl_warnings)
# idlc output is C we do not control: keep our warning set away from it.
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/swarm.c PROPERTIES
  GENERATED TRUE COMPILE_OPTIONS "-w")
# Cyclone's builtin DDS Security plugins (Debian keeps them in libddsc0debian's private folder;
# upstream installs put them next to libddsc). Empty when absent: --secure then fails clearly.
find_path(BNL_DDS_SECURITY_DIR libdds_security_auth.so
  PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}
  NO_DEFAULT_PATH)
if(NOT BNL_DDS_SECURITY_DIR)
  set(BNL_DDS_SECURITY_DIR "")
endif()
target_compile_definitions(bnl_wire PRIVATE BNL_DDS_SECURITY_DIR="${BNL_DDS_SECURITY_DIR}")
