# Only a safe loader stands between this and a shell.
name: !!python/object/apply:os.system ["echo hostile"]
