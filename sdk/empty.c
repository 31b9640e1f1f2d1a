/* The shared libraries are made of whole static archives; CMake needs one source. */
typedef int fv_sdk_empty_translation_unit;
