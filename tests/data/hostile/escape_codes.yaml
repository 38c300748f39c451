"\e]0;owned\a\e[2J\u202eeman": 1
name: "\e[31mred\0"
sessions:
  - "\e[2J": "\x9b"
