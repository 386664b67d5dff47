# Every document with snippets marked `<!-- runnable -->` gets a test that runs them
# with this build's hdisim and checks what they print (tests/repo/doc_snippets.py).
add_dependencies(${target} hdisim)
add_test(NAME DocSnippets.Harness COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/doc_snippets.py --self-test)
file(GLOB_RECURSE hdisim_docs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/docs/*.md)
foreach(doc ${hdisim_docs})
  file(STRINGS ${doc} marks REGEX "^<!-- runnable -->$")
  # docs/python.md runs the Python module, which the sanitizer build has not.
  if(doc MATCHES "/python\\.md$" AND NOT TARGET hdisim_python)
    continue()
  endif()
  if(marks)
    file(RELATIVE_PATH name ${CMAKE_SOURCE_DIR}/docs ${doc})
    string(REGEX REPLACE "[/.]" "_" name ${name})
    add_test(NAME DocSnippets.${name}
      COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/doc_snippets.py ${CMAKE_SOURCE_DIR} $<TARGET_FILE_DIR:hdisim> ${doc})
    set_tests_properties(DocSnippets.${name} PROPERTIES TIMEOUT 120)
  endif()
endforeach()
