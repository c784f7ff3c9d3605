#pragma once
// Genome JSON (docs/formats.md): {"format": "quadevo-genome", "version": 1,
// "joints": [...], "meta": {...}}. Doubles round-trip bit-exactly.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "genome/genome.hpp"

namespace quadevo {

// `meta` (optional, any object) is carried along untouched, e.g. fitness.
nlohmann::json genome_to_json(const Genome& g, const nlohmann::json& meta = nlohmann::json());
std::string genome_to_text(const Genome& g, const nlohmann::json& meta = nlohmann::json());

// Throws InputError "<file>: <path>: expected ..., got ..." on any defect.
Genome genome_from_json(const nlohmann::json& j, const std::string& file, const GenomeLimits& limits);
Genome genome_from_text(const std::string& text, const std::string& file, const GenomeLimits& limits);
Genome load_genome_file(const std::filesystem::path& path, const GenomeLimits& limits);

// A genome file's whole content. meta is null when the file has none.
struct GenomeDocument {
  Genome genome;
  nlohmann::json meta;
};
GenomeDocument genome_document_from_json(const nlohmann::json& j, const std::string& file, const GenomeLimits& limits);
GenomeDocument genome_document_from_text(const std::string& text, const std::string& file,
                                         const GenomeLimits& limits);
GenomeDocument load_genome_document(const std::filesystem::path& path, const GenomeLimits& limits);

// Only the meta object of a genome text (null when absent); checks the JSON
// syntax, "format" and "version", not the genome itself.
nlohmann::json genome_meta_from_text(const std::string& text, const std::string& file);

// The limits a genome file is checked against when no run config applies:
// the structural maxima (up to 4 joints, 1..4 neurons, Table II weights).
GenomeLimits file_limits();

}  // namespace quadevo
