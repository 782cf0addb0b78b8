#include "io/provenance.h"

#include <openssl/crypto.h>
#include <openssl/evp.h>

#include <fstream>
#include <memory>

#include "base/data_dir.h"
#include "base/input_error.h"
#include "base/manifest.h"
#include "base/version.h"

namespace vtol::io {

namespace fs = std::filesystem;

std::string Sha256Hex(const fs::path& file) {
  // The built-in SHA-256 is all we use: skip reading the system's openssl.cnf (about 2 ms
  // of every run's start).
  static const bool initialised = OPENSSL_init_crypto(OPENSSL_INIT_NO_LOAD_CONFIG, nullptr) == 1;
  if (!initialised) throw std::runtime_error("OpenSSL could not be initialised");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, 0, "cannot read it to take its SHA-256");
  const std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(),
                                                                    EVP_MD_CTX_free);
  if (!ctx || !EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr)) {
    throw std::runtime_error("OpenSSL could not start a SHA-256");
  }
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    EVP_DigestUpdate(ctx.get(), buffer, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw InputError(file, 0, "read failed while taking its SHA-256");
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_DigestFinal_ex(ctx.get(), digest, &length);
  static const char* hex = "0123456789abcdef";
  std::string text;
  for (unsigned int i = 0; i < length; ++i) {
    text += hex[digest[i] >> 4];
    text += hex[digest[i] & 15];
  }
  return text;
}

Provenance MakeProvenance(const sim::SimModel& model, const fs::path& data_dir,
                          const sim::SceneDef& scene) {
  Provenance p;
  p.version = base::Version();
  p.commit = base::GitCommit();
  p.command = base::Invocation();
  // Where the bytes are: the build tree's share/vtolsim links to the sources.
  std::error_code error;
  p.data_dir = fs::weakly_canonical(fs::absolute(data_dir), error);
  if (error) p.data_dir = fs::absolute(data_dir).lexically_normal();
  std::string schedule_sha;
  for (const fs::path& file : model.files) {
    const std::string name = file.lexically_relative(data_dir).generic_string();
    p.file_sha256.emplace_back(name, Sha256Hex(file));
    if (file.filename() == "table3_stored_guidance.csv") {
      p.schedule_file = name;
      schedule_sha = p.file_sha256.back().second;
    }
  }
  if (scene.guidance.schedule == sim::SceneDef::Guidance::Schedule::kSynthesized) {
    p.schedule = "synthesized";
    p.schedule_file.clear();
    p.schedule_label = "nominal (synthesized)";
    return p;
  }
  // The stored schedule is the report's Table 3 when it is the file this vtolsim was built
  // with (not merely the default directory's, which $VTOLSIM_DATA can move).
  p.schedule = "stored";
  const fs::path shipped = base::ShippedDataDir() / p.schedule_file;
  const bool is_table3 = fs::exists(shipped, error) && Sha256Hex(shipped) == schedule_sha;
  const fs::path dir = p.data_dir.has_filename() ? p.data_dir : p.data_dir.parent_path();
  p.schedule_label =
      is_table3 ? "nominal (Table 3)" : "nominal (stored, " + dir.filename().string() + ")";
  return p;
}

nlohmann::json ToJson(const Provenance& p) {
  nlohmann::json files = nlohmann::json::object();
  for (const auto& [name, sha] : p.file_sha256) files[name] = sha;
  return {{"version", p.version},
          {"commit", p.commit},
          {"command", p.command},
          {"data_dir", p.data_dir.string()},
          {"table_sha256", files},
          {"schedule_flown",
           {{"kind", p.schedule},
            {"file",
             p.schedule_file.empty() ? nlohmann::json(nullptr) : nlohmann::json(p.schedule_file)},
            {"label", p.schedule_label}}}};
}

}  // namespace vtol::io
