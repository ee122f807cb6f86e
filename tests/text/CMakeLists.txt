# tests/text: the header-only helpers of text/ (quoting, JSON text, XML escaping, numbers).
foothold_test(text_test SOURCES quote_test.cc json_text_test.cc numbers_test.cc xml_escape_test.cc
              LIBS foothold_text)
