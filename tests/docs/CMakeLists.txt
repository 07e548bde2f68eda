# Every relative link and image in every *.md of the repository resolves in a clean clone, and
# every anchor names a heading (check_links.py says how). No build needed: it reads the tree.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME DocsLinks.EveryRelativeLinkResolves
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_links.py
                 ${PROJECT_SOURCE_DIR})
