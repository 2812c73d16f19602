// A file the tests fetch through the static table (test/studio/access.cpp).
export const served = true;
