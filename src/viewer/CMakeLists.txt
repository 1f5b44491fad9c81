# Viewer: recording codec, replay HTML writer, cairo frame renderer. Reads recorded state only.
sf_folder_library(sf_viewer sf_core sf_sim PkgConfig::CAIRO fmt::fmt)

# The player's HTML/JS live as plain files here and are compiled into the binary as
# std::string_view constants (viewer_assets/<name>.h), regenerated when a file changes.
set(viewer_asset_dir ${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_assets)
set(viewer_assets
    replay_template.html:kReplayTemplateHtml
    replay_decoder.js:kReplayDecoderJs
    replay_draw.js:kReplayDrawJs
    replay_player.js:kReplayPlayerJs)
set(viewer_asset_headers)
foreach(asset ${viewer_assets})
  string(REPLACE ":" ";" parts ${asset})
  list(GET parts 0 file)
  list(GET parts 1 name)
  string(REPLACE "." "_" stem ${file})
  set(header ${viewer_asset_dir}/${stem}.h)
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/${file} -DOUT=${header} -DNAME=${name}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${file} ${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake
    COMMENT "Embedding viewer asset ${file}"
    VERBATIM)
  list(APPEND viewer_asset_headers ${header})
endforeach()
target_sources(sf_viewer PRIVATE ${viewer_asset_headers})
target_include_directories(sf_viewer PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
