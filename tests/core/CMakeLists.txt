crossroads_unit_test(core SOURCES test_text.cpp test_output.cpp test_interrupt.cpp test_file_kind.cpp test_process.cpp LIBS crossroads_core crossroads_test_support)
