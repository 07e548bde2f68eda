# Every relative link and image in every *.md of the repository resolves in a clean clone, and
# every anchor names a heading (check_links.py says how). No build needed: it reads the tree.
# The self-test runs the checker on a small tree with known broken links, so it is shown to fail.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME DocsLinks.EveryRelativeLinkResolves
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_links.py
                 ${PROJECT_SOURCE_DIR})
add_test(NAME DocsLinks.SelfTestFindsEveryBrokenLink
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_links.py --self-test)
