# homogen_gallery: the gallery's pages over the renders of lessons/CMakeLists.txt.
# gallery.cpp the program; manifest.cpp the lessons and their pictures, about.cpp each
# lesson's --about=json, pages.cpp the HTML, shell.cpp the commands as a shell reads them.
add_executable(homogen_gallery gallery.cpp about.cpp manifest.cpp pages.cpp shell.cpp)
target_link_libraries(homogen_gallery PRIVATE homogen_lesson homogen_warnings)
target_precompile_headers(homogen_gallery PRIVATE ${HOMOGEN_PRECOMPILED})

# homogen_gallery_pages(TARGET RENDERS): TARGET writes index.html, index.hu.html and
# gallery.css beside the renders of homogen_renders(RENDERS ...), after all of them.
function(homogen_gallery_pages target renders)
  add_custom_target(
    ${target}
    COMMAND homogen_gallery ${PROJECT_BINARY_DIR}/lessons/${renders}.json
    COMMENT "Writing the gallery of ${renders}"
    VERBATIM)
  add_dependencies(${target} homogen_gallery ${renders} ${renders}-animations)
endfunction()

# `gallery`: out/index.html and out/index.hu.html (the `render` build preset builds it).
homogen_gallery_pages(gallery render)
if(HOMOGEN_TESTS)
  homogen_gallery_pages(gallery-test render-gallery-test) # for the browser test
endif()
