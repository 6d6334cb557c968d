# cli/: what every executable's command line shares (bnl_cli): the project version, generated
# here at configure time (CMake project version, plus `git describe` when the source is a git
# checkout), the exit-status footer, readable choice validators and "did you mean" suggestions.
set(BNL_GIT_DESCRIBE "")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --tags --always --dirty
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE bnl_git_describe
    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE bnl_git_rc)
  if(bnl_git_rc EQUAL 0)
    set(BNL_GIT_DESCRIBE "${bnl_git_describe}")
  endif()
endif()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/version.hpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated/cli/version.hpp @ONLY)
bnl_folder_library(bnl_cli ${CMAKE_CURRENT_SOURCE_DIR} DEPS CLI11::CLI11)
target_include_directories(bnl_cli PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
