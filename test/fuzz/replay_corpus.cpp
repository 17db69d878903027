// Replays the fuzz target over files, without libFuzzer: the seed corpus (and
// inputs the fuzzer once found) as a regression test of the ordinary build.
// Usage: fuzz_corpus_replay FILE_OR_DIRECTORY...
// The target aborts on a broken invariant, which fails the test.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv)
{
  std::vector<std::filesystem::path> files;
  for(int i = 1; i < argc; ++i)
  {
    const std::filesystem::path p(argv[i]);
    if(std::filesystem::is_directory(p))
    {
      for(const auto& entry : std::filesystem::directory_iterator(p))
        if(entry.is_regular_file()) files.push_back(entry.path());
    }
    else
      files.push_back(p);
  }
  if(files.empty())
  {
    std::fprintf(stderr, "fuzz_corpus_replay: no input files\n");
    return 1;
  }
  for(const auto& file : files)
  {
    std::ifstream in(file, std::ios::binary);
    if(!in)
    {
      std::fprintf(stderr, "fuzz_corpus_replay: cannot read %s\n", file.string().c_str());
      return 1;
    }
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::printf("%s (%zu bytes)\n", file.filename().string().c_str(), bytes.size());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("%zu inputs replayed, every invariant held\n", files.size());
  return 0;
}
