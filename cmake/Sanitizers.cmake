# QUATFRAME_SANITIZE=ON: build quatframe's own tests and tools with AddressSanitizer and
# UndefinedBehaviorSanitizer, any report fatal (no recovery), so the suite fails on it.
option(QUATFRAME_SANITIZE "Build tests and tools with ASan + UBSan" OFF)
if(QUATFRAME_SANITIZE)
  set(QUATFRAME_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${QUATFRAME_SANITIZER_FLAGS})
  add_link_options(${QUATFRAME_SANITIZER_FLAGS})
endif()
