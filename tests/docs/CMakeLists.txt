# The docs that ship with a clone stand alone and say what the programs say.
# No reference to files that do not ship (the session's shared folder) nor to issue numbers, in
# README.md, docs/, deploy/, scenarios/ and the --help of the programs every build has.
add_test(NAME docs_stand_alone_no_outside_or_issue_references
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_stand_alone.py ${CMAKE_SOURCE_DIR}
                 $<TARGET_FILE:dock-sim> $<TARGET_FILE:dock-design> $<TARGET_FILE:dock-explore>)
# The README's designer's quick start, run as written: its scenario file, dock-design's plan,
# --refine and --robust, a Monte Carlo check and one dock-sim run; every quoted line printed (about 20 s)
add_test(NAME docs_readme_quick_start_runs
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/readme_quick_start.py ${CMAKE_SOURCE_DIR}/README.md
                 ${CMAKE_BINARY_DIR}/bin ${CMAKE_CURRENT_BINARY_DIR}/work/quick_start)
set_tests_properties(docs_readme_quick_start_runs PROPERTIES TIMEOUT 300)
