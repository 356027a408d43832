#pragma once

#include <filesystem>

namespace tp::ros1 {

// Vets a bag's record structure (rosbag format 2.0, wiki.ros.org/Bags/Format/2.0) before
// librosbag_storage reads it: librosbag trusts every length and count it reads and allocates
// what a header says (the rosbag fuzzer made it allocate gigabytes from a 4-byte field), so no
// byte reaches it before this check. Checked: the magic line; every record's header and data
// lengths and every header field's length within what is left; the fields each op needs, of
// their sizes; the bag header's index_pos at a record; a chunk's compression (none, bz2, lz4)
// and uncompressed size (equal to its data when uncompressed, at most 256 MiB otherwise), and
// the records inside an uncompressed chunk; index records of 12 bytes an entry whose offsets
// fall inside their chunk (at a record of an uncompressed one); chunk-info records of 8 bytes
// an entry pointing at a chunk. Throws InputError naming the file and the byte offset.
void checkBagStructure(const std::filesystem::path& bag);

}  // namespace tp::ros1
