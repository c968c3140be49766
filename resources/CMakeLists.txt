# resources/: icons, .qrc, colour maps.
