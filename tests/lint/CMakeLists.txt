# The lint tool (src/lint): one test per warning kind, each asserting the exact
# FILE:LINE:COL: warning: line; no warning for clean objects (a cube, generated shapes);
# exit status, --werror, the summary line and errors. Most tests run build/bin/lint; a few
# call the checks directly (the library srlint, src/lint/checks.h).
sr_test(lint_test lint_test.cpp)
target_link_libraries(lint_test PRIVATE srlint)
add_dependencies(lint_test lint sphere donut cylinder check)
