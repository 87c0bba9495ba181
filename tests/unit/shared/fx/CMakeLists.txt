# Tests of the fixed-point core (shared/include/haptos/fx): every function against double over
# 1e5 fixed-seed inputs with the bound its header documents, plus the edges (saturation and the
# sticky word, division by zero, domains, failed solves). Each prints its measured maximum errors
# ("fx measured: ...").
foreach(part q sqrt trig atan2 exp accum vec_mat rotation solve ldlt ldlt_shared)
  haptos_test(fx_${part}_test SOURCES ${part}_test.cpp DEPS haptos::shared LABELS unit)
endforeach()

# Own program: it replaces the global operator new to count allocations.
haptos_test(fx_no_alloc_test SOURCES no_alloc_test.cpp DEPS haptos::shared LABELS unit)

# The headers are firmware code: they must compile for Cortex-M4F with the firmware flags
# (DESIGN §3), evaluate their constexpr uses there, and reference no allocator, exception runtime
# or soft-float double routine. Runs wherever the bare-metal compiler is installed.
haptos_cortex_m4f_compile_test(fx_headers SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/cortex_m4f_tu.cpp)
