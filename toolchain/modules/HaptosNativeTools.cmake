# Generators (host/tools) always run on the build machine. In a native build they are ordinary
# targets; in a cross build the same sources are configured once more for the build machine as an
# external project (HAPTOS_TOOLS_ONLY=ON) and their programs are used from there.
include_guard(GLOBAL)
include(ExternalProject)

#
# HAPTOS_NATIVE_TOOLS_DIR names a native build of this tree (the host preset's build/host) whose
# generators a cross build uses instead of configuring its own copy: `./haptos test` builds host
# first and passes it to the cross presets, so the generators are compiled once, not four times.
# That build is brought up to date (its generator targets only) before the cross build uses it.
set(HAPTOS_NATIVE_TOOLS_DIR "" CACHE PATH
    "A native build of this tree whose host/tools generators a cross build uses (empty: its own)")
set(_haptos_native_tool_targets haptos-modelgen haptos-model-reference haptos-fxvectors)

if(CMAKE_CROSSCOMPILING)
  if(HAPTOS_NATIVE_TOOLS_DIR)
    if(NOT EXISTS ${HAPTOS_NATIVE_TOOLS_DIR}/CMakeCache.txt)
      message(FATAL_ERROR "HAPTOS_NATIVE_TOOLS_DIR=${HAPTOS_NATIVE_TOOLS_DIR} is not a configured "
                          "build directory (no CMakeCache.txt)")
    endif()
    set(HAPTOS_NATIVE_DIR ${HAPTOS_NATIVE_TOOLS_DIR})
    add_custom_target(haptos_native_tools
      COMMAND ${CMAKE_COMMAND} --build ${HAPTOS_NATIVE_DIR} --target ${_haptos_native_tool_targets}
      COMMENT "Generators from ${HAPTOS_NATIVE_DIR}"
      USES_TERMINAL)
  else()
    set(HAPTOS_NATIVE_DIR ${CMAKE_BINARY_DIR}/native)
    ExternalProject_Add(haptos_native_tools
      SOURCE_DIR ${PROJECT_SOURCE_DIR}
      BINARY_DIR ${HAPTOS_NATIVE_DIR}
      CMAKE_ARGS -DHAPTOS_TOOLS_ONLY=ON -DCMAKE_BUILD_TYPE=Release
      INSTALL_COMMAND ""
      BUILD_ALWAYS ON
      USES_TERMINAL_BUILD ON)
  endif()
endif()

# A tool target must place its program in ${PROJECT_BINARY_DIR}/host/tools
# (set_target_properties(<tool> PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/host/tools)),
# where haptos_native_tool() looks for it in cross builds.
#
# haptos_native_tool(<var> <tool>) — sets <var> to the path of the generator program <tool>
# (a target defined in host/tools) usable in add_custom_command, and <var>_DEPENDS to what the
# command must depend on.
function(haptos_native_tool var tool)
  if(CMAKE_CROSSCOMPILING)
    set(${var} ${HAPTOS_NATIVE_DIR}/host/tools/${tool} PARENT_SCOPE)
    set(${var}_DEPENDS haptos_native_tools PARENT_SCOPE)
  else()
    set(${var} $<TARGET_FILE:${tool}> PARENT_SCOPE)
    set(${var}_DEPENDS ${tool} PARENT_SCOPE)
  endif()
endfunction()
