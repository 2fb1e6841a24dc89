# CMake toolchain file: Debian armel for the Raspberry Pi Zero / Zero W / Pi 1 (ARMv6, BCM2835).
# Debian's arm-linux-gnueabi cross compilers, tuned for the ARM1176JZF-S; libraries and headers
# come from a sysroot of Debian armel packages made by scripts/build-pi.sh (DESIGN.md section 7).
#   cmake -S . -B build-armel -G Ninja -DCMAKE_TOOLCHAIN_FILE=deploy/pi/armel-toolchain.cmake \
#         [-DPLUGTHERM_ARMEL_SYSROOT=DIR]   (default: .cache/armel/sysroot in the source tree)
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR armv6)

if(NOT PLUGTHERM_ARMEL_SYSROOT)
  if(DEFINED ENV{PLUGTHERM_ARMEL_SYSROOT})
    set(PLUGTHERM_ARMEL_SYSROOT "$ENV{PLUGTHERM_ARMEL_SYSROOT}")
  else()
    get_filename_component(PLUGTHERM_ARMEL_SYSROOT "${CMAKE_CURRENT_LIST_DIR}/../../.cache/armel/sysroot" ABSOLUTE)
  endif()
endif()
if(NOT EXISTS "${PLUGTHERM_ARMEL_SYSROOT}/usr/lib/arm-linux-gnueabi")
  message(FATAL_ERROR "no armel sysroot at ${PLUGTHERM_ARMEL_SYSROOT}: run scripts/build-pi.sh")
endif()
# try_compile projects re-read this file: pass the sysroot on to them.
set(ENV{PLUGTHERM_ARMEL_SYSROOT} "${PLUGTHERM_ARMEL_SYSROOT}")
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES PLUGTHERM_ARMEL_SYSROOT)

set(CMAKE_SYSROOT "${PLUGTHERM_ARMEL_SYSROOT}")
set(CMAKE_C_COMPILER arm-linux-gnueabi-gcc)
set(CMAKE_CXX_COMPILER arm-linux-gnueabi-g++)
set(CMAKE_LIBRARY_ARCHITECTURE arm-linux-gnueabi)
# ARM1176JZF-S: ARMv6 with VFPv2. softfp keeps Debian armel's calling convention.
# -Wno-psabi: GCC notes that GCC 7.1 changed how some arguments are passed on ARM (only news for
# code mixed with objects from GCC < 7; Debian 12 armel is all GCC 12).
set(PLUGTHERM_ARMV6_FLAGS "-march=armv6kz -mtune=arm1176jzf-s -mfpu=vfp -mfloat-abi=softfp -Wno-psabi")
set(CMAKE_C_FLAGS_INIT "${PLUGTHERM_ARMV6_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${PLUGTHERM_ARMV6_FLAGS}")

set(CMAKE_FIND_ROOT_PATH "${PLUGTHERM_ARMEL_SYSROOT}")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)   # fastddsgen (Java) runs on the host
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

set(ENV{PKG_CONFIG_DIR} "")
set(ENV{PKG_CONFIG_LIBDIR} "${PLUGTHERM_ARMEL_SYSROOT}/usr/lib/arm-linux-gnueabi/pkgconfig:${PLUGTHERM_ARMEL_SYSROOT}/usr/share/pkgconfig")
set(ENV{PKG_CONFIG_SYSROOT_DIR} "${PLUGTHERM_ARMEL_SYSROOT}")

# No binfmt_misc here: run armel programs (gtest discovery, ctest) through qemu explicitly.
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-arm-static -cpu arm1176 -L "${PLUGTHERM_ARMEL_SYSROOT}")
