# The docs that ship with a clone stand alone and say what the programs say.
# No reference to files that do not ship (the session's shared folder) nor to issue numbers, in
# README.md, docs/, deploy/, scenarios/ and the --help of the programs every build has.
add_test(NAME docs_stand_alone_no_outside_or_issue_references
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_stand_alone.py ${CMAKE_SOURCE_DIR}
                 $<TARGET_FILE:dock-sim> $<TARGET_FILE:dock-design> $<TARGET_FILE:dock-explore>)
