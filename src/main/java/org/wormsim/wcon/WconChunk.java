package org.wormsim.wcon;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.zip.ZipEntry;
import java.util.zip.ZipException;
import java.util.zip.ZipFile;
import org.wormsim.base.InputException;
import org.wormsim.base.Json;

/**
 * One WCON file, plain ({@code .wcon}) or zipped ({@code .wcon.zip}, one WCON file inside), read
 * and checked at the top level: only {@code units}, {@code metadata}, {@code data}, {@code files}
 * and custom {@code @…} keys; {@code units} giving t (a time) and x, y (lengths), every other
 * entry a unit, and ox, oy, cx, cy defaulting to x's and y's; {@code files} naming the other
 * chunks, found by replacing {@code current} in this file's name with each name in {@code prev}
 * and {@code next}.
 *
 * @param file the file
 * @param root its JSON
 * @param units every unit it declares, by field, with the defaults filled in
 * @param neighbours the chunks its {@code files} names
 */
record WconChunk(Path file, JsonNode root, Map<String, WconUnits.Unit> units, List<Path> neighbours) {
    static final String ZIP_SUFFIX = ".wcon.zip";

    static WconChunk read(Path file) {
        JsonNode root = parseJson(file);
        if (!root.isObject()) {
            throw WconReader.broken(file, "top level", "is not a JSON object", "a WCON file is one JSON object");
        }
        return new WconChunk(file, root, units(file, root), neighbours(file, root));
    }

    private static JsonNode parseJson(Path file) {
        String name = file.getFileName().toString();
        try {
            if (name.endsWith(ZIP_SUFFIX)) {
                return parseZip(file);
            }
            JsonNode n = Json.mapper().readTree(file.toFile());
            if (n == null || n.isMissingNode()) {
                throw WconReader.broken(file, "top level", "is empty", "a WCON file is one JSON object");
            }
            return n;
        } catch (NoSuchFileException | java.io.FileNotFoundException e) {
            throw new InputException(file + ": no such file");
        } catch (JsonProcessingException e) {
            JsonLocation at = e.getLocation();
            String where = at == null ? "" : " at line " + at.getLineNr() + ", column " + at.getColumnNr();
            throw new InputException(file + ": not valid JSON" + where + ": " + e.getOriginalMessage());
        } catch (java.io.CharConversionException e) {
            throw new InputException(file + ": not valid JSON text (" + e.getMessage() + ")");
        } catch (IOException e) {
            throw new InputException(file + ": cannot read: " + e.getMessage());
        }
    }

    private static JsonNode parseZip(Path file) throws IOException {
        try (ZipFile zip = new ZipFile(file.toFile())) {
            List<? extends ZipEntry> wcon = zip.stream().filter(e -> !e.isDirectory()).toList();
            if (wcon.size() != 1) {
                throw WconReader.broken(file, "zip", "holds " + wcon.size() + " files",
                        "a zipped WCON file holds exactly one WCON file");
            }
            try (InputStream in = zip.getInputStream(wcon.get(0))) {
                JsonNode n = Json.mapper().readTree(in);
                if (n == null || n.isMissingNode()) {
                    throw WconReader.broken(file, wcon.get(0).getName(), "is empty", "a WCON file is one JSON object");
                }
                return n;
            }
        } catch (ZipException e) {
            throw new InputException(file + ": not a zip archive (" + e.getMessage() + ")");
        }
    }

    private static Map<String, WconUnits.Unit> units(Path file, JsonNode root) {
        JsonNode units = root.get("units");
        if (units == null || !units.isObject()) {
            throw WconReader.broken(file, "units", units == null ? "missing" : "is not an object",
                    "a WCON file has a units object giving at least t, x and y");
        }
        Map<String, WconUnits.Unit> out = new LinkedHashMap<>();
        for (Iterator<Map.Entry<String, JsonNode>> it = units.fields(); it.hasNext();) {
            Map.Entry<String, JsonNode> e = it.next();
            if (!e.getValue().isTextual()) {
                throw WconReader.broken(file, "units." + e.getKey(), "is not a string", "each unit is a string");
            }
            try {
                out.put(e.getKey(), WconUnits.parse(e.getValue().asText()));
            } catch (IllegalArgumentException ex) {
                throw WconReader.broken(file, "units." + e.getKey(), "'" + e.getValue().asText() + "': " + ex.getMessage(),
                        "units are SI or listed units with SI prefixes, compounded with *, / and ^");
            }
        }
        for (String k : List.of("t", "x", "y")) {
            if (!out.containsKey(k)) {
                throw WconReader.broken(file, "units", "no unit for '" + k + "'", "units give at least t, x and y");
            }
        }
        if (!out.get("t").isTime()) {
            throw WconReader.broken(file, "units.t", "'" + out.get("t").text() + "' is not a time", "t is a time");
        }
        for (String k : List.of("x", "y", "ox", "oy", "cx", "cy")) {
            out.putIfAbsent(k, out.get(k.substring(k.length() - 1)));
            WconUnits.Unit u = out.get(k);
            if (!u.isLength() && !u.isPixel()) {
                throw WconReader.broken(file, "units." + k, "'" + u.text() + "' is not a length",
                        "x, y and their offsets and centroids are lengths");
            }
        }
        if (out.get("x").isPixel() != out.get("y").isPixel() || out.get("ox").isPixel() != out.get("x").isPixel()
                || out.get("cx").isPixel() != out.get("x").isPixel()) {
            throw WconReader.broken(file, "units", "mixes pixels with physical lengths",
                    "positions of one file are in one kind of length");
        }
        return out;
    }

    private static List<Path> neighbours(Path file, JsonNode root) {
        JsonNode files = root.get("files");
        if (files == null) {
            return List.of();
        }
        if (!files.isObject() || !files.path("current").isTextual() || files.get("current").asText().isEmpty()) {
            throw WconReader.broken(file, "files", "needs a non-empty string 'current'",
                    "files has current (part of this file's name), prev and next (the other chunks)");
        }
        String current = files.get("current").asText();
        String name = file.getFileName().toString();
        int at = name.lastIndexOf(current);
        if (at < 0) {
            throw WconReader.broken(file, "files.current", "'" + current + "' is not part of the file name '" + name + "'",
                    "files.current names this chunk within its file name");
        }
        List<Path> out = new ArrayList<>();
        for (String dir : List.of("prev", "next")) {
            JsonNode list = files.get(dir);
            if (list == null || list.isNull()) {
                continue;
            }
            List<JsonNode> names = new ArrayList<>();
            if (list.isArray()) {
                list.forEach(names::add);
            } else {
                names.add(list);
            }
            for (int i = 0; i < names.size(); i++) {
                JsonNode n = names.get(i);
                if (!n.isTextual()) {
                    throw WconReader.broken(file, "files." + dir, "entry " + i + " is not a string",
                            "files.prev and files.next list chunk names");
                }
                String other = name.substring(0, at) + n.asText() + name.substring(at + current.length());
                Path p;
                try {
                    p = file.resolveSibling(other);
                } catch (java.nio.file.InvalidPathException e) {
                    throw WconReader.broken(file, "files." + dir + "[" + i + "]", "chunk '" + other + "' is not a file name",
                            "files.prev and files.next list chunk names");
                }
                if (!Files.isRegularFile(p)) {
                    throw WconReader.broken(file, "files." + dir + "[" + i + "]", "chunk '" + other + "' not found beside it",
                            "every chunk named in files exists in the same folder");
                }
                out.add(p);
            }
        }
        return out;
    }
}
