# SPDX-License-Identifier: GPL-2.0-only
build_lib_example(
  NAME highway-intent
  SOURCE_FILES highway-intent.cc
  LIBRARIES_TO_LINK ${libintent-sharing}
                    ${libcore}
)
