# Helpers shared by every EuroSim target.

# Warnings are set per target (not globally) so that third-party headers pulled in as SYSTEM stay quiet.
function(eurosim_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor
    -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wnull-dereference -Wformat=2)
endfunction()
