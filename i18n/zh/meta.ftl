# 语言本身：<html lang> 的标签和语言名。
lang-tag = zh-CN
lang-name = 简体中文
