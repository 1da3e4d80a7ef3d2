# QUATFRAME_SANITIZE=ON: build quatframe's own tests and tools with AddressSanitizer and
# UndefinedBehaviorSanitizer, any report fatal (no recovery), so the suite fails on it.
option(QUATFRAME_SANITIZE "Build tests and tools with ASan + UBSan" OFF)
if(QUATFRAME_SANITIZE)
  set(QUATFRAME_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${QUATFRAME_SANITIZER_FLAGS})
  add_link_options(${QUATFRAME_SANITIZER_FLAGS})
endif()

# QUATFRAME_TSAN=ON: ThreadSanitizer (clang), for the frame buffer's stress test; any report
# fatal (run it with TSAN_OPTIONS=halt_on_error=1). Not together with QUATFRAME_SANITIZE.
option(QUATFRAME_TSAN "Build with ThreadSanitizer" OFF)
if(QUATFRAME_TSAN)
  if(QUATFRAME_SANITIZE)
    message(FATAL_ERROR "QUATFRAME_TSAN and QUATFRAME_SANITIZE cannot be combined")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
