# Build-time check (cmake -P) that a layer includes no third-party header it does not link.
# -DLAYER=<name> -DFORBIDDEN=<prefix;...> -DFILES=<file;...> -DSTAMP=<file>
# FORBIDDEN holds the header prefixes of the dependency groups the layer does not link
# (cmake/TriMPSDependencies.cmake); a match fails the build naming the file and the header.
set(problems "")
foreach(file IN LISTS FILES)
  file(STRINGS "${file}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*<")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*<([^>]*)>.*" "\\1" header "${line}")
    foreach(prefix IN LISTS FORBIDDEN)
      if(header MATCHES "^${prefix}")
        string(APPEND problems "\n  ${file}: #include <${header}>")
      endif()
    endforeach()
  endforeach()
endforeach()
if(problems)
  message(FATAL_ERROR "TriMPS layer '${LAYER}' includes headers of a library it does not link:${problems}\n"
                      "Only the layers that link a dependency group may include it (packages/CMakeLists.txt).")
endif()
file(WRITE "${STAMP}" "ok\n")
