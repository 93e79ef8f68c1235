# Native build of the SPIDAR-H device core: a static library, the C unit tests (CTest)
# and a benchmark. The WebAssembly and Cortex-M builds are build-wasm.sh and build-arm.sh.
cmake_minimum_required(VERSION 3.16)
project(spidar_core C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(SPIDAR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(SPIDAR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The core is the same freestanding code that the other builds compile; the flags that
# matter for it (no errno from sqrt, no double promotion) are shared with build-*.sh.
add_library(spidar_core STATIC
  spidar/cobs.c
  spidar/crc16.c
  spidar/device.c
  spidar/frame.c
  spidar/geometry.c
  spidar/linalg.c
  spidar/messages.c
  spidar/position.c
  spidar/stream.c
  spidar/tension.c
  spidar/watchdog.c)
target_include_directories(spidar_core PUBLIC spidar)
target_compile_options(spidar_core PRIVATE
  -ffreestanding -fno-math-errno
  -Wall -Wextra -Wshadow -Wdouble-promotion -Wstrict-prototypes -Werror)

add_library(spidar_test_support STATIC test/json.c test/check.c)
target_include_directories(spidar_test_support PUBLIC test)
target_compile_options(spidar_test_support PRIVATE -Wall -Wextra -Werror)

set(SPIDAR_VECTORS ${CMAKE_CURRENT_SOURCE_DIR}/vectors/spidar-vectors.json)

enable_testing()
foreach(name codec vectors fuzz position tension watchdog device)
  add_executable(test_${name} test/test_${name}.c)
  target_link_libraries(test_${name} PRIVATE spidar_core spidar_test_support m)
  target_compile_options(test_${name} PRIVATE -Wall -Wextra -Werror)
  add_test(NAME ${name} COMMAND test_${name} ${SPIDAR_VECTORS})
endforeach()

# Tests that need Node: the vectors file must be what its generator produces, and the
# committed WebAssembly module must load with no imports and work through its ABI.
find_program(NODE_EXECUTABLE node)
if(NODE_EXECUTABLE)
  add_test(NAME vectors_up_to_date
    COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/vectors/generate-vectors.mjs --check)
  add_test(NAME wasm_module
    COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test/wasm_module.mjs
            ${CMAKE_CURRENT_SOURCE_DIR}/../public/wasm/spidar_core.wasm ${SPIDAR_VECTORS})
endif()

# The other two builds, when their toolchains are installed: the committed module must be
# what the sources build to, and the Cortex-M build must link without any library.
find_program(EMCC_EXECUTABLE emcc)
if(EMCC_EXECUTABLE AND NODE_EXECUTABLE)
  add_test(NAME wasm_reproducible COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build-wasm.sh --check)
endif()
find_program(ARM_CC_EXECUTABLE arm-none-eabi-gcc)
if(ARM_CC_EXECUTABLE)
  add_test(NAME arm_freestanding COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build-arm.sh)
endif()

add_executable(spidar_bench bench/spidar_bench.c)
target_link_libraries(spidar_bench PRIVATE spidar_core m)
target_compile_options(spidar_bench PRIVATE -Wall -Wextra -Werror)
